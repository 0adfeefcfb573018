"""Scene → `RenderPlan`: which features the scene uses, so which shader variants, resources and passes.

The plan is data (frozen dataclasses, `types.py`); the renderer only carries it out. A feature the scene does
not use has no define, no resource and no pass in it (`build.py` asks each feature unit).
"""

from framework.plan.build import PlanBuilder, PlanUnit, make_plan  # noqa: F401
from framework.plan.types import (CORE_PASSES, DrawPlan, MeshPlan, Part, PassPlan, ProgramPlan, RenderPlan,  # noqa: F401
                                  TexturePlan)
