"""Box spaces: gymnasium.spaces.Box when gymnasium is importable, else lwm's own Box with the
same attributes (shape, low, high, dtype, sample(), seed(), contains())."""
import numpy as np

try:  # optional at run time
    import gymnasium as _gymnasium
except ImportError:  # pragma: no cover - depends on the machine
    _gymnasium = None


class Box:
    """A box of float64 arrays, low <= x <= high per dimension (bounds may be infinite)."""

    def __init__(self, low, high, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype).copy()
        self.high = np.asarray(high, dtype=self.dtype).copy()
        if self.low.shape != self.high.shape:
            raise ValueError(f"Box: low {self.low.shape} and high {self.high.shape} must have one shape")
        if np.any(self.low > self.high):
            raise ValueError("Box: low must not exceed high")
        self.shape = self.low.shape
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._rng

    def sample(self):
        """Uniform where both bounds are finite; a shifted exponential where one is; normal where none."""
        lo, hi = self.low, self.high
        out = np.empty(self.shape, dtype=self.dtype)
        fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
        both = fin_lo & fin_hi
        out[both] = self._rng.uniform(lo[both], hi[both])
        only_lo = fin_lo & ~fin_hi
        out[only_lo] = lo[only_lo] + self._rng.exponential(size=int(only_lo.sum()))
        only_hi = ~fin_lo & fin_hi
        out[only_hi] = hi[only_hi] - self._rng.exponential(size=int(only_hi.sum()))
        none = ~fin_lo & ~fin_hi
        out[none] = self._rng.normal(size=int(none.sum()))
        return out

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def box(low, high, seed=None):
    """A gymnasium Box when gymnasium is importable, else lwm.spaces.Box."""
    if _gymnasium is not None:
        b = _gymnasium.spaces.Box(np.asarray(low, np.float64), np.asarray(high, np.float64), dtype=np.float64)
        if seed is not None:
            b.seed(seed)
        return b
    return Box(low, high, seed=seed)
