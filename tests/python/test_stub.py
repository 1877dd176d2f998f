"""The type stub asr_sim/__init__.pyi against the live module: the same names, classes with the
same members (read-only properties as @property, constructors where the class has one) and
functions and methods with the same parameters."""

import ast
import inspect
import pathlib
import re

import pytest

import asr_sim

REPO = pathlib.Path(__file__).resolve().parents[2]


def stub_path():
    beside = pathlib.Path(asr_sim.__file__).with_name("__init__.pyi")
    return beside if beside.exists() else REPO / "python" / "asr_sim" / "__init__.pyi"


@pytest.fixture(scope="module")
def stub():
    path = stub_path()
    if not path.exists():
        pytest.fail(f"no type stub at {path}")
    return ast.parse(path.read_text(), filename=str(path))


def public(name):
    return not name.startswith("_")


def decorators(node):
    return {ast.unparse(d) for d in node.decorator_list}


def assigned_names(node):
    if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
        return [node.target.id]
    if isinstance(node, ast.Assign):
        return [t.id for t in node.targets if isinstance(t, ast.Name)]
    return []


def top_level(tree):
    """The names the stub defines at module level (imports aside): name -> [nodes]."""
    out = {}
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            out.setdefault(node.name, []).append(node)
        for name in assigned_names(node):
            out.setdefault(name, []).append(node)
    return out


class Member:
    """What a class body of the stub says about one name."""

    def __init__(self):
        self.functions = []  # the FunctionDefs (several for @overload)
        self.getter = False  # @property
        self.setter = False  # @name.setter
        self.attribute = False  # name: T (a plain, writable attribute)


def members(cls_node):
    out = {}
    for node in cls_node.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            m = out.setdefault(node.name, Member())
            decos = decorators(node)
            if "property" in decos:
                m.getter = True
            elif f"{node.name}.setter" in decos:
                m.setter = True
            else:
                m.functions.append(node)
        for name in assigned_names(node):
            out.setdefault(name, Member()).attribute = True
    return out


# ---- parameters: (name, kind, has a default) ----

def stub_parameters(fn, method):
    a = fn.args
    positional = a.posonlyargs + a.args
    first_default = len(positional) - len(a.defaults)
    params = [(p.arg, "positional", i >= first_default) for i, p in enumerate(positional)]
    if a.vararg:
        params.append(("*" + a.vararg.arg, "var", False))
    params += [(p.arg, "keyword", d is not None) for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        params.append(("**" + a.kwarg.arg, "var", False))
    if method and "staticmethod" not in decorators(fn):
        assert params and params[0][0] in ("self", "cls"), f"{fn.name}: no self parameter"
        params = params[1:]
    return params


KINDS = {
    inspect.Parameter.POSITIONAL_ONLY: "positional",
    inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
    inspect.Parameter.KEYWORD_ONLY: "keyword",
}


def python_parameters(fn, method):
    params = []
    for p in inspect.signature(fn).parameters.values():
        if p.kind is inspect.Parameter.VAR_POSITIONAL:
            params.append(("*" + p.name, "var", False))
        elif p.kind is inspect.Parameter.VAR_KEYWORD:
            params.append(("**" + p.name, "var", False))
        else:
            params.append((p.name, KINDS[p.kind], p.default is not inspect.Parameter.empty))
    return params[1:] if method else params


def split_top_level(text):
    """`text` split at the commas outside brackets and quotes."""
    parts, depth, quote, current = [], 0, None, ""
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
            continue
        current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def pybind_signatures(fn, name, method):
    """The parameter lists of a pybind11 function from its docstring (one per overload)."""
    signatures = []
    for line in (fn.__doc__ or "").splitlines():
        match = re.match(rf"^(?:\d+\. )?{re.escape(name)}\((.*)\) -> .*$", line.strip())
        if not match:
            continue
        params, kind = [], "positional"
        for part in split_top_level(match.group(1)):
            if part == "/":
                continue
            if part == "*":
                kind = "keyword"
                continue
            head = part.split("=", 1)[0].split(":", 1)[0].strip()
            if head.startswith("*"):
                params.append((head, "var", False))
                kind = "keyword"
            else:
                params.append((head, kind, "=" in part))
        signatures.append(params[1:] if method else params)
    return signatures


def is_pybind(obj):
    return type(obj).__name__ in ("builtin_function_or_method", "instancemethod") or (
        inspect.isroutine(obj) and not inspect.isfunction(obj))


def check_parameters(fn_nodes, live, name, method, where):
    """Every stub definition of `name` (overloads included) against the live callable."""
    for node in fn_nodes:
        stub = stub_parameters(node, method)
        overloaded = "overload" in decorators(node)
        if is_pybind(live):
            candidates = pybind_signatures(live, name, method)
            assert candidates, f"{where}: no signature in the docstring of the live {name}"
        else:
            candidates = [python_parameters(live, method)]
        if overloaded:  # an overload narrows defaults away: names and kinds must agree
            stub = [p[:2] for p in stub]
            candidates = [[p[:2] for p in c] for c in candidates]
        assert stub in candidates, (
            f"{where}: the stub's parameters {stub} differ from the module's "
            f"{candidates if len(candidates) > 1 else candidates[0]}")


def has_constructor(cls):
    """Whether the class defines a constructor. A pybind11 class without py::init has none: its
    __init__ is a slot wrapper raising "No constructor defined!"."""
    for k in cls.__mro__:
        if k is object or k.__module__ == "pybind11_builtins":
            continue
        if "__init__" in vars(k):
            return type(vars(k)["__init__"]).__name__ != "wrapper_descriptor"
    return False


def instance_attributes(cls):
    """`self.x = ...` names of a pure-Python class's methods (attributes no class holds)."""
    names = set()
    for k in cls.__mro__:
        if k is object or k.__module__ == "pybind11_builtins":
            continue
        try:
            tree = ast.parse(inspect.getsource(k).strip())
        except (OSError, TypeError, SyntaxError):
            continue
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store)
                    and isinstance(node.value, ast.Name) and node.value.id == "self"):
                names.add(node.attr)
    return names


def class_nodes(tree):
    return [n for n in tree.body if isinstance(n, ast.ClassDef) and public(n.name)]


def function_nodes(tree):
    out = {}
    for n in tree.body:
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)) and public(n.name):
            out.setdefault(n.name, []).append(n)
    return out


# ---- (a) the names ----

def test_stub_defines_every_name_of_all_and_no_other(stub):
    defined = {name for name in top_level(stub) if public(name)}
    exported = set(asr_sim.__all__)
    assert sorted(exported - defined) == [], "names of asr_sim.__all__ the stub lacks"
    assert sorted(defined - exported) == [], "names the stub defines beyond asr_sim.__all__"


def test_stub_all_matches_module_all(stub):
    nodes = top_level(stub).get("__all__")
    assert nodes, "the stub has no __all__"
    assert sorted(ast.literal_eval(nodes[-1].value)) == sorted(asr_sim.__all__)


def test_stub_kinds_match(stub):
    for name, nodes in top_level(stub).items():
        if not public(name):
            continue
        live = getattr(asr_sim, name, None)
        if isinstance(nodes[0], ast.ClassDef):
            assert inspect.isclass(live), f"{name} is a class in the stub, not in the module"
        elif isinstance(nodes[0], (ast.FunctionDef, ast.AsyncFunctionDef)):
            assert callable(live) and not inspect.isclass(live), (
                f"{name} is a function in the stub, not in the module")


def test_py_typed_marker():
    assert stub_path().with_name("py.typed").exists(), "no py.typed beside the stub"


# ---- (b) the classes ----

def test_stub_members_exist_on_live_classes(stub):
    problems = []
    for node in class_nodes(stub):
        cls = getattr(asr_sim, node.name)
        extra = instance_attributes(cls)
        for name, m in members(node).items():
            where = f"{node.name}.{name}"
            if name == "__init__":
                if not has_constructor(cls):
                    problems.append(f"{where}: the stub has a constructor, the module none")
                continue
            if name.startswith("__"):
                continue
            if not public(name):
                problems.append(f"{where}: a private name in the stub")
                continue
            if not hasattr(cls, name):
                if not (m.attribute and name in extra):
                    problems.append(f"{where}: not in the module")
                continue
            static = inspect.getattr_static(cls, name)
            if isinstance(static, property):
                writable = static.fset is not None
                if m.functions:
                    problems.append(f"{where}: a method in the stub, a property in the module")
                elif writable and not (m.attribute or m.setter):
                    problems.append(f"{where}: read-only in the stub, writable in the module")
                elif not writable and (m.attribute or m.setter):
                    problems.append(f"{where}: writable in the stub, read-only in the module")
            elif callable(static) or isinstance(static, (staticmethod, classmethod)):
                if not m.functions:
                    problems.append(f"{where}: a method in the module, not in the stub")
            elif not m.attribute:
                problems.append(f"{where}: an attribute in the module, not in the stub")
    assert problems == []


def test_live_class_members_are_in_stub(stub):
    problems = []
    for node in class_nodes(stub):
        cls = getattr(asr_sim, node.name)
        declared = members(node)
        if has_constructor(cls) and "__init__" not in declared:
            problems.append(f"{node.name}.__init__: a constructor the stub lacks")
        for name in dir(cls):
            if not public(name) or hasattr(object, name):
                continue
            if name not in declared:
                problems.append(f"{node.name}.{name}: in the module, not in the stub")
    assert problems == []


def test_method_parameters(stub):
    problems = []
    for node in class_nodes(stub):
        cls = getattr(asr_sim, node.name)
        for name, m in members(node).items():
            if not m.functions or (name.startswith("__") and name != "__init__"):
                continue
            if name == "__init__" and not has_constructor(cls):
                continue  # reported by test_stub_members_exist_on_live_classes
            live = getattr(cls, name, None)
            if live is None:
                continue  # reported by test_stub_members_exist_on_live_classes
            try:
                check_parameters(m.functions, live, name, True, f"{node.name}.{name}")
            except AssertionError as e:
                problems.append(str(e))
    assert problems == []


# ---- (c) the functions ----

PYTHON_FUNCTIONS = ["run", "evaluate", "step_images", "register_strategy"]


@pytest.mark.parametrize("name", PYTHON_FUNCTIONS)
def test_python_function_parameters(stub, name):
    nodes = function_nodes(stub).get(name)
    assert nodes, f"the stub has no function {name}"
    live = getattr(asr_sim, name)
    assert inspect.isfunction(live), f"asr_sim.{name} is no longer written in Python"
    expected = list(inspect.signature(live).parameters)
    for node in nodes:
        assert [p[0] for p in stub_parameters(node, False)] == expected
    check_parameters(nodes, live, name, False, name)


def test_extension_function_parameters(stub):
    problems = []
    for name, nodes in function_nodes(stub).items():
        if name in PYTHON_FUNCTIONS or not hasattr(asr_sim, name):
            continue
        try:
            check_parameters(nodes, getattr(asr_sim, name), name, False, name)
        except AssertionError as e:
            problems.append(str(e))
    assert problems == []
