"""Which deck keys may change on restart.

A restart continues the physics of the checkpoint: changing materials, bodies, kernels or the
integrator would silently make a different run.  Only run-control keys may change (end time,
output cadence, checkpoint cadence, rank layout) and the thresholds at which a run stops
(integrator.dt_min, integrator.dt_collapse: a run stopped by one may be continued with it
relaxed); each change is logged.

A checkpoint written by an older version lacks the keys added since; its deck is read through
today's schema first, so a new key counts as changed only when this deck sets it away from its
default (the older run had the default's behaviour, or none at all, for a safeguard).  Where a
new key's default changed the physics, its EOS declares what the older runs did (BEFORE_KEYS,
e.g. Mie-Grueneisen's linear expanded form): the checkpoint's deck takes that, and a restart
under today's default is refused with the key named.
"""
from __future__ import annotations

import pydantic
import yaml

from ..errors import DeckError
from ..physics.eos.registry import EOS_MODULES

MAY_CHANGE = ("run.end_time", "run.max_steps", "run.snapshot_every", "run.diagnostics_every",
              "run.progress", "run.output_dir", "run.name", "output.", "checkpoint.",
              "parallel.rebalance_threshold", "integrator.dt_min", "integrator.dt_collapse")


def _flatten(node, prefix=""):
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _flatten(value, f"{prefix}{key}.")
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from _flatten(value, f"{prefix}{k}.")
    else:
        yield prefix[:-1], node


def check_restart_changes(checkpoint_deck_text: str, deck) -> list[str]:
    """Changes between the checkpoint's deck and this one: a list of allowed changes (to log);
    raises DeckError naming the first change that is not allowed."""
    old = dict(_flatten(_with_defaults(yaml.safe_load(checkpoint_deck_text), type(deck))))
    new = dict(_flatten(deck.model_dump(mode="json")))
    changes = []
    for key in sorted(set(old) | set(new)):
        if old.get(key) == new.get(key):
            continue
        allowed = any(key == rule or (rule.endswith(".") and key.startswith(rule))
                      for rule in MAY_CHANGE)
        text = f"{key}: {old.get(key)!r} -> {new.get(key)!r}"
        if not allowed:
            raise DeckError(key, new.get(key), f"cannot change on restart (the checkpoint has "
                            f"{old.get(key)!r}); only run control may change: "
                            f"{', '.join(MAY_CHANGE)}")
        changes.append(text)
    return changes


def _with_defaults(raw, schema):
    """The checkpoint's resolved deck with today's defaults filled in (or, for a key whose
    default changed the physics, what runs before it had); as stored when today's schema no
    longer accepts it (a key since removed), so the comparison then names that key."""
    for material in (raw.get("materials") or {}).values() if isinstance(raw, dict) else ():
        eos = material.get("eos") if isinstance(material, dict) else None
        module = EOS_MODULES.get(eos.get("type")) if isinstance(eos, dict) else None
        for key, before in getattr(module, "BEFORE_KEYS", {}).items():
            eos.setdefault(key, before)
    try:
        return schema.model_validate(raw).model_dump(mode="json")
    except pydantic.ValidationError:
        return raw
