"""Configs: load_config() and the immutable Config it returns.

Every config goes through mfswarm's one YAML loader and its validation: a file as `--config`
gives it, a dict turned into YAML text (so that a problem keeps its key and a line), or the
paper's defaults; overrides are the CLI's `--set key=value`. New keys of the config need no
change here: the loader and its field table know them.
"""
import json
import math
import numbers
import os
import re
from collections.abc import Mapping, Sequence

from . import _core
from .errors import ConfigError
from .immutable import Immutable

DICT_SOURCE = "<dict>"  # what messages name as the file of a config given as a dict
_PLAIN_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def _scalar(value, where, quote_strings=True):
    """A Python value as YAML scalar text: null, true/false, an integer, the shortest float that
    reads back to the same bits, or a string (double-quoted unless `quote_strings` is off, as
    `--set` takes it)."""
    if value is None:
        return "null"
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value) if quote_strings else value
    raise TypeError(f"{where}: a {type(value).__name__} is not a config value (give a number, "
                    "a string, a bool, a list or a dict)")


def _key(k, where):
    if not isinstance(k, str):
        raise TypeError(f"{where}: the config's keys are strings, got {k!r}")
    return k if _PLAIN_KEY.match(k) else json.dumps(k)


def _flow(value, where, quote_strings=True):
    """A value in YAML's flow style: [a, b], {k: v}."""
    if isinstance(value, Mapping):
        items = (f"{_key(k, where)}: {_flow(v, f'{where}.{k}')}" for k, v in value.items())
        return "{" + ", ".join(items) + "}"
    if isinstance(value, Sequence) and not isinstance(value, str):
        return "[" + ", ".join(_flow(v, f"{where}[]") for v in value) + "]"
    if hasattr(value, "tolist") and not isinstance(value, numbers.Number):  # a NumPy array
        return _flow(value.tolist(), where, quote_strings)
    return _scalar(value, where, quote_strings)


def _is_list(value):
    return isinstance(value, Sequence) and not isinstance(value, str)


def config_yaml(config):
    """The YAML text a dict config is loaded from: one key per line, sections as block maps, a
    list of maps (users.hotspots) one map per line, other lists and maps in flow style. A
    ConfigError's line for a dict is a line of this text."""
    if not isinstance(config, Mapping):
        raise TypeError(f"a config dict is a Mapping, got {type(config).__name__}")
    lines = []

    def block(m, indent, where):
        for k, v in m.items():
            here = f"{where}.{k}" if where else str(k)
            head = " " * indent + _key(k, here) + ":"
            if isinstance(v, Mapping) and v:
                lines.append(head)
                block(v, indent + 2, here)
            elif _is_list(v) and v and all(isinstance(item, Mapping) for item in v):
                lines.append(head)  # one item (a hotspot) per line, as the dump writes them
                for k2, item in enumerate(v):
                    lines.append(" " * (indent + 2) + "- " + _flow(item, f"{here}[{k2}]"))
            else:
                lines.append(f"{head} {_flow(v, here)}")

    block(config, 0, "")
    return "\n".join(lines) + "\n"


def override_texts(overrides):
    """{"mfg.gamma": 10, "wind.model": "ou"} as the CLI's --set texts ["mfg.gamma=10", ...];
    a string value goes in as written, as on the command line."""
    if overrides is None:
        return []
    if not isinstance(overrides, Mapping):
        raise TypeError("overrides are a dict of keys and values, e.g. {\"mfg.gamma\": 10}")
    return [f"{k}={_flow(v, k, quote_strings=False)}" for k, v in overrides.items()]


class Config(Immutable):
    """A validated, immutable scenario: every key of `mfswarm config`, in the CLI's units.

    config["mfg.gamma"] reads a key; to_dict() gives the sections as dicts; dump() the canonical
    YAML that `mfswarm config` prints (and that loads back to the same scenario, bit for bit).
    A changed config is a new one: load_config(config, {"mfg.gamma": 1}).
    """
    __slots__ = ()
    _changed_one = "make a changed one with mfswarm.load_config(config, {key: value})"

    @property
    def source(self):
        """The config file, "<dict>", or None for the paper's defaults."""
        return self._impl.source or None

    def dump(self):
        return self._impl.dump()

    def to_dict(self):
        return self._impl.to_dict()

    def keys(self):
        """Every key of the field table, "section.name", in the dump's order."""
        return list(_core.field_keys())

    def __getitem__(self, key):
        value = self.to_dict()
        for part in key.split("."):
            if not isinstance(value, dict) or part not in value:
                raise KeyError(f"{key}: not a key of this config (mfswarm config lists them)")
            value = value[part]
        return value

    def with_overrides(self, overrides):
        """A new config: this one with `overrides` ({"mfg.gamma": 1}) applied and validated."""
        return Config(self._impl.with_overrides(override_texts(overrides)))

    def differing_keys(self, other):
        """The keys whose values differ from `other`'s (doubles compared bit for bit)."""
        return list(self._impl.differing_keys(as_config(other)._impl))

    def __eq__(self, other):
        return isinstance(other, Config) and not self._impl.differing_keys(other._impl)

    __hash__ = None

    def __repr__(self):
        d = self.to_dict()
        g = d["geometry"]
        return (f"<mfswarm.Config {self.source or 'defaults'}: dims {g['dims']}, "
                f"{g['num_uavs']} UAVs, T = {d['time']['horizon']} s, "
                f"gamma = {d['mfg']['gamma']}, congestion {d['costs']['congestion']}>")


def _check_readable(path):
    """Python's own OSError (FileNotFoundError, PermissionError, IsADirectoryError) for a file
    that cannot be opened."""
    with open(path, "rb"):
        pass


def load_config(source=None, overrides=None):
    """A validated, immutable Config.

    source: a YAML file (as --config), a dict of sections ({"mfg": {"gamma": 10}}), a Config,
    or None for the paper's defaults. overrides: the CLI's --set keys, {"mfg.gamma": 10}.
    Raises ConfigError (a ValueError) with the CLI's messages, naming key, file and line, and
    OSError when the file cannot be read.
    """
    sets = override_texts(overrides)
    if source is None:
        return Config(_core.default_config(sets))
    if isinstance(source, Config):
        return Config(source._impl.with_overrides(sets))
    if isinstance(source, Mapping):
        text = config_yaml(source)
        try:
            return Config(_core.load_config_text(text, DICT_SOURCE, sets))
        except ConfigError as e:
            e.yaml = text  # the text its lines refer to
            raise
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        _check_readable(path)
        return Config(_core.load_config_file(path, sets))
    raise TypeError(f"load_config takes a file name, a dict, a Config or None, not "
                    f"{type(source).__name__}")


def as_config(config):
    """`config` as a Config: a Config itself, or what load_config takes."""
    return config if isinstance(config, Config) else load_config(config)
