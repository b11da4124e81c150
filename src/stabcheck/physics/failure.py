"""Why a condition could not be analysed, as a value: a kind and its detail, with one formatter.

A failure is not a check that fails (a verdict, rules.base.FAIL) nor an input error (io: exit 2 with file,
line and key); it is a condition whose analysis produced nothing to judge. ``str(failure)`` is the sentence the
reports print; ``hint`` says what to look at in the file (a file condition's input error is the sentence,
then the hint).
"""

from __future__ import annotations

from dataclasses import dataclass

SINGULAR = "singular"  # the mass matrix M of the equations cannot be inverted (numpy.linalg.solve)
NO_CONVERGENCE = "no-convergence"  # LAPACK's eigenvalue iteration did not converge
NOT_FINITE = "not-finite"  # an intermediate result overflowed (or is NaN)
KINDS = (SINGULAR, NO_CONVERGENCE, NOT_FINITE)

_SENTENCE = {
    SINGULAR: "the equations cannot be solved ({detail})",
    NO_CONVERGENCE: "the equations cannot be solved ({detail})",
    NOT_FINITE: "{detail} is not a finite number; the numbers overflow in the analysis",
}
# What a file's input error adds after the sentence (engine), with its own leading punctuation.
_HINT = {
    SINGULAR: ": the mass matrix of the equations is singular; check the acceleration derivatives (the keys "
    "ending in dot) against the mass and the inertias, and the file's units",
    NO_CONVERGENCE: " (check the derivatives' magnitudes and the file's units)",
    NOT_FINITE: " (check their magnitudes and the file's units)",
}


@dataclass(frozen=True, slots=True)
class Failure:
    """``kind``: one of KINDS; ``detail``: LAPACK's message, or the name of the first non-finite result."""

    kind: str
    detail: str

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown failure kind {self.kind!r}")

    def __str__(self) -> str:
        return _SENTENCE[self.kind].format(detail=self.detail)

    @property
    def hint(self) -> str:
        return _HINT[self.kind]
