"""Progress reporting for ``inertigrasp.plan(..., progress=...)``.

The planner calls ``progress(done, total)`` from the thread that called
``plan`` after each chunk of candidates (16, doubling up to 256), holding the
GIL only for that call. Any callable works; ``TqdmProgress`` draws a tqdm
bar (python3-tqdm)::

    with inertigrasp.TqdmProgress(desc="horse") as bar:
        result = inertigrasp.plan(obj, progress=bar)

Raising from the callable (or pressing Ctrl-C) cancels the plan at the next
chunk boundary; the exception propagates out of ``plan``.
"""


class TqdmProgress:
    """A ``progress`` callable that updates a tqdm bar (tqdm imported lazily)."""

    def __init__(self, **tqdm_kwargs):
        from tqdm import tqdm

        tqdm_kwargs.setdefault("unit", "candidate")
        self.bar = tqdm(total=None, **tqdm_kwargs)

    def __call__(self, done, total):
        if self.bar.total != total:
            self.bar.total = total
            self.bar.refresh()
        self.bar.update(done - self.bar.n)

    def close(self):
        """Closes the bar (done by the context manager)."""
        self.bar.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
