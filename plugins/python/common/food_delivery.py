"""The food-delivery trigger logic (paper, Section 3), shared by the three
Python triggers. Each takes the parameters `patient` (a person's id) and
`room` (a room of the map). "Alone" means that perception sees nobody but
the patient in the room; the mobility is the clinical record
`<patient>.mobility` (`self-sufficient` | `needs-help` | `bedridden`).
"""

from componentize_py_types import Err
from wit_world.imports import knowledge, perception
from wit_world.imports.types import Context, Verdict

MOBILITIES = ("self-sufficient", "needs-help", "bedridden")

# Each rule: (mobility, alone) -> whether its alternative applies.
RULES = {
    # Alternative 1: the patient can take the meal, or someone else in the room hands it over.
    "self-care-or-company": lambda mobility, alone: mobility == "self-sufficient" or not alone,
    # Alternative 2: the patient cannot take the meal and nobody else is in the room.
    "needs-help-alone": lambda mobility, alone: mobility != "self-sufficient" and alone,
    # Alternative 3: the patient is bedridden and alone.
    "bedridden-alone": lambda mobility, alone: mobility == "bedridden" and alone,
}


def param(ctx: Context, name: str) -> str:
    """The value of the trigger parameter `name`."""
    for p in ctx.params:
        if p.name == name:
            return p.value
    raise Err(f"missing trigger parameter `{name}`")


def verdict(ctx: Context, rule: str) -> Verdict:
    """Evaluates the rule named `rule` (a key of RULES) in the situation."""
    if rule not in RULES:
        raise Err(f"unknown rule `{rule}`: use one of {', '.join(RULES)}")
    patient = param(ctx, "patient")
    room = param(ctx, "room")
    key = f"{patient}.mobility"
    mobility = knowledge.get(key)
    if mobility is None:
        raise Err(f"no clinical record `{key}`")
    if mobility not in MOBILITIES:
        raise Err(f"`{key}` is `{mobility}`, not one of {', '.join(MOBILITIES)}")
    others = perception.count_in_room(room, patient)
    holds = RULES[rule](mobility, others == 0)
    return Verdict(holds=holds, reason=f"{patient} {mobility}, {others} other people in {room}")
