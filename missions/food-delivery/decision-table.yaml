# The expected alternative of `deliver_meal` for a case, as data: what a
# hospital would decide by hand, kept apart from the trigger plugins so that a
# wrong trigger shows up as an adaptation failure (`adaptask experiment`,
# docs/experiment.md).
#
# The conditions are read from the world of the case at the moment of the
# decision: `mobility` is the clinical state of `patient`; `company` is
# `alone` when no visitor or nurse is inside `room`, else `accompanied`.
# Rules are tried in order; the first whose conditions all hold gives the
# expected alternative; a rule without conditions always holds. A list is
# an order of preference: the first alternative the mission has loaded counts
# (`adaptask experiment --alternatives`); a rule naming none is skipped.
task: deliver_meal
patient: inpatient
room: patient_room
rules:
  - when: { mobility: bedridden, company: alone }
    expect: [bed_table_service, assistant_places_meal]   # before alternative 3, the assistant served
  - when: { mobility: needs-help, company: alone }
    expect: assistant_places_meal
  - expect: tray_handover
