"""The one dispatcher from a plan to its recipe: a paint (pipeline.py) or an edit (editing.py). The CLI and
batch run every plan through here.

    metrics = run(plan(cfg, RunOptions(out="runs/sample")))
"""
from __future__ import annotations

from . import editing, pipeline
from .plan import Plan

RECIPES = {"paint": pipeline.run, "edit": editing.run_edit}


def run(p: Plan, models=None) -> dict:
    """Run a plan with the recipe of its kind; returns the run's metrics."""
    return RECIPES[p.kind](p, models)
