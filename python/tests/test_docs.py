"""Every keyword a function takes is documented: its docstring (what help()
shows) has an entry for it (the name at the start of a line, then its
meaning, unit and default), and python/gwimpact.pyi has it in the
function's signature, with DEFAULTS' default, and the same docstring. A
keyword added to a function (or to the scene keywords) without its entry
fails here, and so does an entry of a keyword that is gone."""

import ast
import inspect
import re

import gwimpact
import pytest

from conftest import REPO

PYI = REPO / "python" / "gwimpact.pyi"

FUNCTIONS = sorted(
    name for name in dir(gwimpact)
    if not name.startswith("_") and inspect.isbuiltin(getattr(gwimpact, name))
)

# a call of each function that takes **scene and fails right after reading its
# keywords (a bad speed, bracket or axis): it tells a keyword taken from one refused
PROBES = {
    "simulate": lambda **kw: gwimpact.simulate("smooth", -1.0, **kw),
    "contacts": lambda **kw: gwimpact.contacts("smooth", -1.0, **kw),
    "sweep": lambda **kw: gwimpact.sweep("smooth", [-1.0], **kw),
    "threshold": lambda **kw: gwimpact.threshold("smooth", v_lo=-1.0, **kw),
    "map": lambda **kw: gwimpact.map("smooth", x="bad", y="bad", **kw),
    "work_precision": lambda **kw: gwimpact.work_precision("smooth", -1.0, **kw),
    # (refused without a bearing, right after its keywords are read)
    "touchdown": lambda **kw: gwimpact.touchdown("smooth", **kw),
    "fit": lambda **kw: gwimpact.fit([0.1], [0.5], surface="smooth", fit={"gamma": None},
                                     v_lo=-1.0, **kw),
}


def takes(call, key, value):
    """Whether `call` takes keyword `key` (it fails, but not for the keyword)."""
    try:
        call(**{key: value})
    except TypeError as e:
        if "unexpected keyword argument" in str(e):
            assert f"'{key}'" in str(e), e
            return False
        return True
    except ValueError:
        return True
    return True


def keywords(name):
    """The parameters of function `name`: its signature's, and the scene
    keywords its **scene takes (every one of DEFAULTS is tried)."""
    f = getattr(gwimpact, name)
    params = inspect.signature(f).parameters.values()
    named = [p.name for p in params if p.kind != p.VAR_KEYWORD]
    if not any(p.kind == p.VAR_KEYWORD for p in params):
        return named
    probe = PROBES[name]
    assert not takes(probe, "not_a_keyword", 1.0)
    return named + [k for k, v in gwimpact.DEFAULTS.items() if takes(probe, k, v)]


ENTRY = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*(?:, [A-Za-z_][A-Za-z0-9_]*)*)(?: {2,}\S|$)", re.M)


def entries(doc):
    """The names the docstring has an entry for (a name or "a, b, c" at the
    start of a line, then two spaces or the end of the line)."""
    return {n for m in ENTRY.finditer(inspect.cleandoc(doc)) for n in m.group(1).split(", ")}


def stub():
    """{name: (parameters, {parameter: default}, docstring)} of the .pyi's
    functions, and of Surface (its __init__) and Surface.replace."""
    out = {}

    def add(key, fn, doc_node):
        args = fn.args
        names = [a.arg for a in args.posonlyargs + args.args + args.kwonlyargs if a.arg != "self"]
        defaults = {}
        for a, d in zip(args.kwonlyargs, args.kw_defaults):
            if d is not None:
                defaults[a.arg] = ast.literal_eval(d)
        pos = args.posonlyargs + args.args
        for a, d in zip(pos[len(pos) - len(args.defaults):], args.defaults):
            defaults[a.arg] = ast.literal_eval(d)
        out[key] = (names, defaults, ast.get_docstring(doc_node, clean=True))

    for node in ast.parse(PYI.read_text()).body:
        if isinstance(node, ast.FunctionDef):
            add(node.name, node, node)
        if isinstance(node, ast.ClassDef) and node.name == "Surface":
            for sub in node.body:
                if isinstance(sub, ast.FunctionDef) and sub.name == "__init__":
                    add("Surface", sub, node)
                if isinstance(sub, ast.FunctionDef) and sub.name == "replace":
                    add("Surface.replace", sub, sub)
    return out


def test_the_module_has_the_functions_checked_here():
    assert FUNCTIONS == ["contacts", "curves", "fit", "map", "simulate", "surfaces", "sweep",
                         "threshold", "touchdown", "velocities", "work_precision"]
    assert set(PROBES) <= set(FUNCTIONS)


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_keyword_has_an_entry_in_the_docstring_and_the_stub(name):
    taken = keywords(name)
    doc = getattr(gwimpact, name).__doc__
    assert set(taken) == entries(doc), (
        f"{name}(): keywords without an entry: {sorted(set(taken) - entries(doc))}; "
        f"entries of no keyword: {sorted(entries(doc) - set(taken))}")
    names, defaults, stub_doc = stub()[name]
    assert sorted(names) == sorted(taken), f"gwimpact.pyi: {name}{tuple(names)}"
    assert stub_doc == inspect.cleandoc(doc), f"gwimpact.pyi: the docstring of {name} differs"
    for k, v in defaults.items():
        if k in gwimpact.DEFAULTS:
            assert v == gwimpact.DEFAULTS[k], f"gwimpact.pyi: {name}({k}={v!r})"


def test_the_surface_and_its_replace_list_their_keywords():
    taken = list(inspect.signature(gwimpact.Surface).parameters)
    assert taken[0] == "name" and len(taken) == 10
    assert entries(gwimpact.Surface.__doc__) >= set(taken)
    s = gwimpact.surfaces()["smooth"]
    for k in taken:
        assert s.replace(**{k: getattr(s, k)}) == s
    with pytest.raises(TypeError, match="unexpected keyword argument 'not_a_keyword'"):
        s.replace(not_a_keyword=1.0)
    assert entries(gwimpact.Surface.replace.__doc__) == set(taken)
    st = stub()
    for key, doc in (("Surface", gwimpact.Surface.__doc__),
                     ("Surface.replace", gwimpact.Surface.replace.__doc__)):
        names, _, stub_doc = st[key]
        assert sorted(names) == sorted(taken), key
        assert stub_doc == inspect.cleandoc(doc), f"gwimpact.pyi: the docstring of {key} differs"


def test_the_physics_keywords_are_all_but_the_solvers_and_every_default_is_used():
    solver = {"solver", "rtol", "atol", "step", "accuracy"}
    assert set(keywords("work_precision")) >= set(gwimpact.DEFAULTS) - solver
    assert not set(keywords("work_precision")) & solver
    for name in ("simulate", "sweep", "threshold", "map"):
        assert set(keywords(name)) >= set(gwimpact.DEFAULTS), name
