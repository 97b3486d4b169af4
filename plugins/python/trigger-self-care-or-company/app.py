"""The trigger `trigger-self-care-or-company` in Python: the rule `self-care-or-company` of
`food_delivery` (plugins/python/common)."""

import food_delivery
import wit_world
from wit_world.imports.types import Context, Verdict


class WitWorld(wit_world.WitWorld):
    def evaluate(self, ctx: Context) -> Verdict:
        return food_delivery.verdict(ctx, "self-care-or-company")
