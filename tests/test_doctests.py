"""Every example in the docstrings of the core and the formats runs and shows what it says."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import shapespace
import shapespace.io

MODULES = sorted({f"{package.__name__}.{info.name}" for package in (shapespace, shapespace.io)
                  for info in pkgutil.iter_modules(package.__path__) if not info.ispkg})


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0


def test_the_public_entry_points_have_examples():
    with_examples = {name for name in MODULES if doctest.DocTestFinder().find(importlib.import_module(name))
                     and any(t.examples for t in doctest.DocTestFinder().find(importlib.import_module(name)))}
    assert {"shapespace.mesh", "shapespace.jobs", "shapespace.methods", "shapespace.kinematics",
            "shapespace.io.registry", "shapespace.warmup"} <= with_examples
