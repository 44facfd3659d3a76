"""What every executor returns, and the one error type it raises (docs/framescript.md)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


class ExecutorError(RuntimeError):
    """A runtime could not run a FrameScript; the message says which resource or call failed."""


@dataclass
class Result:
    images: list[np.ndarray]                      # one H x W x 4 uint8 per frame, row 0 = top
    timings: dict                                 # {"pipeline_create_ms", "frames": [...]} 
    device: str = ""                              # adapter / renderer name
    validation_messages: list[str] = field(default_factory=list)
    # the FrameScript's per-frame "readback" textures: one {texture: array} per frame (empty
    # dicts where a frame lists none). Executors that do not read them back leave it [].
    readbacks: list[dict[str, np.ndarray]] = field(default_factory=list)
