"""The base of the module's result objects: a wrapper of one object of the C++ extension, never
changed once made (a changed config, policy or run is a new one)."""


class Immutable:
    __slots__ = ("_impl",)

    def __init__(self, impl):
        object.__setattr__(self, "_impl", impl)

    def __setattr__(self, name, value):
        raise AttributeError(f"a {type(self).__name__} is immutable; {self._changed_one}")

    _changed_one = "make a new one"
