"""The simulation loop runs with the objects that existed before it frozen out of collections."""

from __future__ import annotations

import gc
import weakref

from balance.sim.frozen_gc import frozen_gc
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import flat_feet_scene


class _Node:
    """A container that can sit in a reference cycle."""

    def __init__(self) -> None:
        self.other: _Node | None = None


def test_frozen_objects_leave_collections_and_new_cycles_are_still_freed() -> None:
    """Inside the block every object tracked on entry is frozen (none walked by a collection);
    a reference cycle made inside is still freed by gc.collect(); a nested block leaves the
    outer freeze in place; after the outer block nothing is frozen."""
    assert gc.get_freeze_count() == 0
    before = len(gc.get_objects())
    with frozen_gc():
        assert gc.get_freeze_count() >= before
        a, b = _Node(), _Node()
        a.other, b.other = b, a
        alive = weakref.ref(a)
        del a, b
        gc.collect()
        assert alive() is None  # made after the freeze: collected
        with frozen_gc():
            pass
        assert gc.get_freeze_count() >= before  # the nested exit did not unfreeze
    assert gc.get_freeze_count() == 0


def test_the_harness_loop_runs_frozen() -> None:
    """During `run` (seen from its schedule callback) the objects of the loaded models are
    frozen (a full collection of them takes ~30 ms, 30 control steps); after it, none is."""
    prepared = prepare_validation(flat_feet_scene(0.0), ValidationSettings())
    seen = []
    run(prepared.world, prepared.controller, duration=0.01,
        schedule=lambda t, controller: seen.append(gc.get_freeze_count()))
    assert len(seen) == 10 and min(seen) > 10_000
    assert gc.get_freeze_count() == 0
