"""Scene → `RenderPlan`: which features the scene uses, so which shader variants, resources and passes.

The plan is data (frozen dataclasses, `types.py`); the renderer only carries it out. A feature the scene does
not use has no define, no resource and no pass in it (`build.py` asks each feature unit).
"""

from framework.plan.types import (CORE_PASSES, DrawPlan, MeshPlan, PassPlan, ProgramPlan, RenderPlan,  # noqa: F401
                                  TexturePlan)


def __getattr__(name: str):
    # build.py imports the feature units, which import types.py: loaded on first use, so either side may come first
    if name in ("make_plan", "PlanBuilder"):
        from framework.plan import build

        return getattr(build, name)
    raise AttributeError(f"module 'framework.plan' has no attribute {name!r}")
