"""Progress of long calls: progress=True draws a tqdm bar (tqdm.auto: a text bar in a terminal,
a widget in a notebook); a callable receives the latest numbers as a dict instead, about every
0.05 s while they change; None or False shows nothing."""
import contextlib


class _Bar:
    """A tqdm bar fed the dicts of one kind of work."""

    def __init__(self, kind):
        from tqdm.auto import tqdm  # Debian's python3-tqdm
        self.kind = kind
        self.bar = tqdm(desc=kind, unit=_UNITS.get(kind, "it"), leave=False, dynamic_ncols=True)

    def __call__(self, d):
        total, done, postfix = _SHAPES[self.kind](d)
        if total and self.bar.total != total:
            self.bar.total = total
        self.bar.n = done
        if postfix:
            self.bar.set_postfix_str(postfix, refresh=False)
        self.bar.refresh()

    def close(self):
        self.bar.close()


def _solve(d):
    postfix = ""
    if "residual_velocity" in d:
        postfix = (f"residual m {d['residual_density']:.2e}  v {d['residual_velocity']:.2e}  "
                   f"(tolerance {d['tolerance']:.1e})")
    return int(d["max_iterations"]), int(d["iteration"]), postfix


def _simulate(d):
    rep = min(int(d["replications_done"]) + 1, int(d["replications_total"]))
    return (int(d["steps_total"]), int(d["steps_done"]),
            f"rep {rep}/{int(d['replications_total'])}  t {d['time']:.1f}/{d['horizon']:g} s")


def _nash(d):
    return (int(d["total"]), int(d["done"]),
            f"N = {int(d['size'])} ({int(d['size_index']) + 1} of {int(d['sizes'])} sizes)")


def _tune(d):
    return (int(d["max_evaluations"]), int(d["evaluations"]),
            f"value {d['value']:.6g} -> metric {d['metric']:.6g}")


_SHAPES = {"solve": _solve, "simulate": _simulate, "nash": _nash, "tune": _tune}
_UNITS = {"solve": "iteration", "simulate": "step", "nash": "replication", "tune": "solve"}


@contextlib.contextmanager
def reporter(kind, progress):
    """The callable the C++ side hands its numbers to, for `progress` as the API takes it."""
    if progress is None or progress is False:
        yield None
    elif progress is True:
        bar = _Bar(kind)
        try:
            yield bar
        finally:
            bar.close()
    elif callable(progress):
        yield progress
    else:
        raise TypeError("progress is True (a bar), False or None (nothing), or a callable")
