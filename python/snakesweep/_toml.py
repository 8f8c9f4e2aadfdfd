"""Python values as the TOML of a snakesweep config (docs/config.md), so that keyword arguments
and dicts are read and checked by the config reader itself. Only what a config holds:
numbers, booleans, strings, lists of them, tables of them (inline, as in `k = {from = 0,
to = 1, num = 5}`) and arrays of tables ([[walls]], [[zip]])."""
import math
import numbers

# The top level's arrays of tables and tables: everything else is a parameter of [fixed].
ARRAYS_OF_TABLES = ("walls", "boxes", "ramps", "zip")
TOP_LEVEL = ("name", "description", "preset")


def value(v, where):
    """One TOML value; TypeError naming `where` for what a config cannot hold."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        f = float(v)
        if math.isnan(f):
            return "nan"
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return repr(f)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, dict):
        return "{" + ", ".join(f"{key(k)} = {value(x, f'{where}.{k}')}" for k, x in v.items()) + "}"
    if hasattr(v, "tolist"):  # numpy arrays and scalars
        return value(v.tolist(), where)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    raise TypeError(f"key '{where}': expected a number, a boolean, a string or a list of them, got {type(v).__name__}")


def key(k):
    k = str(k)
    return k if k.replace("_", "").replace("-", "").isalnum() else value(k, k)


def table(name, d):
    lines = [f"[{name}]"] if name else []
    lines += [f"{key(k)} = {value(v, (name + '.' if name else '') + str(k))}" for k, v in d.items()]
    return "\n".join(lines) + "\n"


def config_text(config):
    """The TOML text of a config given as a dict: {"name": ..., "fixed": {...}, "vary": {...},
    "zip": [{...}], "walls": [{...}], "classify": {...}, ...}."""
    if not isinstance(config, dict):
        raise TypeError(f"a config is a dict or a path, got {type(config).__name__}")
    parts = [table("", {k: v for k, v in config.items() if not isinstance(v, (dict, list, tuple))})]
    for k, v in config.items():
        if isinstance(v, dict):
            parts.append(table(k, v))
        elif isinstance(v, (list, tuple)):
            if k not in ARRAYS_OF_TABLES:
                raise TypeError(f"key '{k}': a list at the top level must be one of {', '.join(ARRAYS_OF_TABLES)}")
            for i, item in enumerate(v):
                if not isinstance(item, dict):
                    raise TypeError(f"key '{k}[{i}]': expected a dict of the fields, got {type(item).__name__}")
                parts.append(f"[[{k}]]\n" + table("", item))
    return "\n".join(p for p in parts if p.strip())


def simulation_text(params):
    """The config of one simulation given as keyword arguments: parameters of [fixed], walls,
    boxes and ramps as lists of dicts, preset as a name."""
    top = {k: params[k] for k in TOP_LEVEL if k in params}
    fixed = {k: v for k, v in params.items() if k not in TOP_LEVEL and k not in ARRAYS_OF_TABLES}
    config = dict(top)
    config["fixed"] = fixed
    for k in ("walls", "boxes", "ramps"):
        if k in params:
            config[k] = list(params[k])
    if "zip" in params:
        raise TypeError("key 'zip': a simulation has one value per key (zip is for snakesweep.run)")
    return config_text(config)
