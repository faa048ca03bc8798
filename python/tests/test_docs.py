"""help() on every public name: a numpydoc docstring (checked by numpydoc's
own validator) whose Examples run, here, as doctests."""

import doctest
import inspect

import numpy as np
import pytest

import trampedach as tr

# Every public object and, for the classes, their public methods and properties.
PUBLIC = [name for name in tr.__all__ if name not in ("RELATIONS", "TRIANGULATIONS")]
METHODS = [f"Grid.{name}" for name, v in vars(tr.Grid).items() if not name.startswith("_")]


def obj(path):
    o = tr
    for part in path.split("."):
        o = getattr(o, part)
    return o


def run_examples(name, o):
    """The doctests of one object's own docstring: (attempted, failures, report)."""
    out = []
    finder = doctest.DocTestFinder(recurse=False)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    for test in finder.find(o, name, module=False, globs={"np": np}):
        runner.run(test, out=out.append)
    return runner.summarize(verbose=False) + ("".join(out),)


@pytest.mark.parametrize("name", ["trampedach"] + PUBLIC + METHODS)
def test_examples_run(name):
    o = tr if name == "trampedach" else obj(name)
    failed, attempted, report = run_examples(name, o)
    assert attempted > 0, f"{name}: no Examples"
    assert failed == 0, report


@pytest.mark.parametrize("name", PUBLIC + METHODS)
def test_numpydoc(name):
    from numpydoc.validate import validate

    o = obj(name)
    # Not required: an extended summary (ES01) and See Also (SA01) everywhere;
    # the records document their fields as Attributes, not Parameters (PR01);
    # the summary on the line of the opening quotes, as PEP 257 has it (GL01,
    # which older numpydoc releases check).
    ignore = {"ES01", "SA01", "GL01"}
    if isinstance(o, type) and issubclass(o, tuple):
        ignore |= {"PR01"}
    errors = [(code, msg) for code, msg in validate("trampedach." + name)["errors"] if code not in ignore]
    assert not errors, f"trampedach.{name}: {errors}"


def test_signatures_are_visible():
    assert str(inspect.signature(tr.Grid)) .startswith("(path")
    assert "Initialize self" not in (tr.Grid.__init__.__doc__ or "")
    assert list(inspect.signature(tr.Grid.__init__).parameters) == ["self", "path", "triangulation", "relation"]
    for name in ["alpha", "hopf_q", "atmosphere"]:
        params = list(inspect.signature(getattr(tr, name)).parameters)
        assert params[:2] == ["teff", "logg"], name


def test_module_functions_document_the_default_grid():
    assert "default grid" in tr.alpha.__doc__ and "grid.alpha" not in tr.alpha.__doc__
    assert "trampedach.alpha(5772, 4.438)" in tr.alpha.__doc__
    assert "grid.alpha(5772, 4.438)" in tr.Grid.alpha.__doc__


def test_help_shows_types_not_forward_references():
    """help(trampedach) shows each record's fields with their types, not
    ForwardRef('Floats') (postponed annotations left unevaluated)."""
    import pydoc

    text = pydoc.render_doc(tr, renderer=pydoc.plaintext)
    assert "ForwardRef" not in text
    for record in [tr.Boundary, tr.Hopf]:
        assert "ForwardRef" not in str(inspect.signature(record)), record
