"""The table of models: every model the front door (:mod:`evs.models.runs`) runs, by name.

A model is its module, ``evs.models.<module>``, whose ``MODEL`` is its row
(:class:`evs.models.model.Model`: its scene adapter, methods, options, refusals and cost law,
defined beside the model); :data:`MODULES` lists them, one line each. :func:`register` adds a
row from anywhere (a user's model, a test's toy), and :class:`evs.models.runs.Settings` takes a
row itself too, as ``solve_ivp`` takes an ``OdeSolver`` class.
"""

from __future__ import annotations

import importlib

from evs.models.model import Model

# The table: one module per model, its MODEL the row (the engine first: the default model).
MODULES = ("engine", "lattice_ode", "chain_scene")

MODELS: dict[str, Model] = {}


def register(model: Model) -> Model:
    """Add ``model`` to :data:`MODELS` (a row of the same name is replaced); returns it.

    Raises:
        TypeError: ``model`` is not a :class:`Model`.
    """
    if not isinstance(model, Model):
        raise TypeError(f"{model!r} is not a Model (evs.models.model.Model)")
    MODELS[model.name] = model
    return model


def model_of(model: str | Model) -> Model:
    """The row of ``model``: a name in :data:`MODELS`, or a row itself (registered on the way).

    Raises:
        ValueError: an unknown name (the message lists them).
    """
    if isinstance(model, Model):
        return model if MODELS.get(model.name) is model else register(model)
    if model not in MODELS:
        raise ValueError(f"unknown model {model!r}: allowed {', '.join(MODELS)}")
    return MODELS[model]


def register_modules(names: tuple[str, ...] | None = None) -> dict[str, Model]:
    """Import the module of every model in ``names`` (default :data:`MODULES`) and register its
    ``MODEL``; returns the table."""
    for name in MODULES if names is None else names:
        register(importlib.import_module(f"evs.models.{name}").MODEL)
    return MODELS


register_modules()
