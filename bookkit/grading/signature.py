"""The signed stamp in a handed-out notebook's metadata: who it is for, and its numbers.

``metadata["bookkit_grading"]`` holds the student id, the exercise, every question's
parameters and ``HMAC-SHA256(secret, canonical JSON of those three)``. The grader takes
the parameters from a stamp only after :func:`verify` (constant-time comparison, from
:mod:`hmac`), so a student who edits the numbers, or submits another student's notebook,
is found out.
"""

from __future__ import annotations

import hashlib
import hmac
import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

__all__ = ["METADATA_KEY", "Stamp", "read_stamp", "sign", "verify"]

METADATA_KEY = "bookkit_grading"


@dataclass(frozen=True)
class Stamp:
    """The grading stamp of one notebook.

    Examples
    --------
    >>> s = sign(b"k" * 16, Stamp(student="s01", exercise="5.3", params={"period": {"eps": 0.1}}))
    >>> verify(b"k" * 16, s), verify(b"x" * 16, s)
    (True, False)
    """

    student: str
    exercise: str
    params: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    signature: str = ""

    def payload(self) -> bytes:
        """The signed bytes: canonical JSON of student, exercise and parameters."""
        return json.dumps({"student": self.student, "exercise": self.exercise,
                           "params": self.params}, sort_keys=True,
                          separators=(",", ":")).encode("utf-8")

    def as_metadata(self) -> dict[str, Any]:
        """The stamp as notebook metadata (JSON types only)."""
        return {"student": self.student, "exercise": self.exercise,
                "params": {k: dict(v) for k, v in self.params.items()},
                "signature": self.signature}


def sign(secret: bytes, stamp: Stamp) -> Stamp:
    """The stamp with its signature."""
    digest = hmac.new(secret, stamp.payload(), hashlib.sha256).hexdigest()
    return Stamp(stamp.student, stamp.exercise, stamp.params, digest)


def verify(secret: bytes, stamp: Stamp) -> bool:
    """Whether the stamp's signature is the secret's signature of its contents."""
    expected = hmac.new(secret, stamp.payload(), hashlib.sha256).hexdigest()
    return hmac.compare_digest(expected, stamp.signature)


def read_stamp(nb: Mapping[str, Any]) -> Stamp | None:
    """The stamp of a notebook (a JSON dict), or None if it has none or it is malformed.

    Examples
    --------
    >>> read_stamp({"metadata": {}}) is None
    True
    >>> read_stamp({"metadata": {METADATA_KEY: Stamp("s01", "5.3").as_metadata()}}).student
    's01'
    """
    meta = nb.get("metadata") if isinstance(nb, Mapping) else None
    raw = meta.get(METADATA_KEY) if isinstance(meta, Mapping) else None
    if not isinstance(raw, Mapping):
        return None
    student, exercise = raw.get("student"), raw.get("exercise")
    params, signature = raw.get("params", {}), raw.get("signature")
    if not (isinstance(student, str) and isinstance(exercise, str)
            and isinstance(signature, str) and isinstance(params, Mapping)
            and all(isinstance(k, str) and isinstance(v, Mapping) for k, v in params.items())):
        return None
    return Stamp(student, exercise, {k: dict(v) for k, v in params.items()}, signature)
