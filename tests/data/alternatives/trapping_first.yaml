# A fault for the end-to-end tests: the highest-priority alternative of
# food-delivery's `deliver_meal`, whose trigger (`fault-trap`) panics inside
# the sandbox. The robot must report the trap and choose the next
# alternative whose trigger holds.
name: trapping_first
refines: deliver_meal
priority: 100
trigger:
  plugin: fault-trap
  params: { patient: inpatient }
  skills: [read_clinical_record]

roles:
  carrier:
    managed: true

root:
  task: deliver_meal_trapping
  role: carrier
  skill: navigate
  params: { place: patient_table }
