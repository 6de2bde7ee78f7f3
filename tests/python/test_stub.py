"""The type stub (sensornoise/__init__.pyi) describes the package as it is:
every public name, and every function's parameters in order with the same
defaults present."""
import ast
import inspect
import os

import sensornoise as sn


def stub_functions():
    path = os.path.join(os.path.dirname(sn.__file__), "__init__.pyi")
    tree = ast.parse(open(path, encoding="utf-8").read())
    functions, classes = {}, {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            functions[node.name] = node
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
    return functions, classes


def params(node):
    args = node.args
    names = [a.arg for a in args.args]
    with_default = names[len(names) - len(args.defaults):] if args.defaults else []
    return names, with_default


def runtime_params(function):
    sig = inspect.signature(function)
    names = [p.name for p in sig.parameters.values()]
    return names, [p.name for p in sig.parameters.values() if p.default is not inspect.Parameter.empty]


def test_every_public_name_is_in_the_stub():
    functions, classes = stub_functions()
    missing = [name for name in sn.__all__ if name not in functions and name not in classes]
    assert missing == []


def test_function_signatures_match():
    functions, _ = stub_functions()
    for name, node in functions.items():
        assert hasattr(sn, name), f"the stub has {name}, the package does not"
        assert params(node) == runtime_params(getattr(sn, name)), name


def test_method_signatures_match():
    _, classes = stub_functions()
    for cls_name, methods in classes.items():
        cls = getattr(sn, cls_name)
        for name, node in methods.items():
            if name.startswith("__"):
                continue
            attr = inspect.getattr_static(cls, name)
            if isinstance(attr, property):
                continue
            function = attr.__func__ if isinstance(attr, (classmethod, staticmethod)) else attr
            stub_names, stub_defaults = params(node)
            names, defaults = runtime_params(function)
            assert (stub_names, stub_defaults) == (names, defaults), f"{cls_name}.{name}"
