"""`linear`: plain vertex interpolation, the baseline every other method is measured against."""

from __future__ import annotations

import numpy as np

from .base import Decoder


class Linear(Decoder):
    """Each vertex on the straight line between its two aligned positions."""

    name = "linear"
    summary = "plain vertex interpolation, the baseline"
    collapses = True

    def decode(self, t: float) -> np.ndarray:
        m = self.morph
        return (1.0 - t) * m.start_pose + t * m.end_pose
