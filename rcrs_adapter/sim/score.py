"""Scores, evaluated after every cycle (fire off, so only civilians count).

* RCRS's ``RSL21ScoreFunction``: ``A * exp(-5 * (1 - H / (10000 * N)))`` with N
  civilians, A of them alive (HP > 0) and H the sum of their HP (the dead count 0).
  Its maximum is N.
* The paper's score: civilians alive + average health proportion,
  ``A + H / (10000 * N)``; its maximum is N + 1.

Both are 0 for a scenario without civilians.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

__all__ = ["Scores", "rsl21", "paper_score", "scores_of"]

MAX_HP = 10000


@dataclass(frozen=True)
class Scores:
    """Both scores of one cycle, and what they are made of."""

    rsl21: float
    paper: float
    civilians_alive: int
    civilians: int
    hp_sum: int


def rsl21(hps: Iterable[int]) -> float:
    """RCRS's RSL21 score of the civilians' HP values.

    >>> round(rsl21([10000] * 7 + [0, 0]), 3)
    2.304
    >>> rsl21([10000, 10000])
    2.0
    """
    values = [max(0, int(h)) for h in hps]
    if not values:
        return 0.0
    alive = sum(1 for h in values if h > 0)
    return alive * math.exp(-5.0 * (1.0 - sum(values) / (MAX_HP * len(values))))


def paper_score(hps: Iterable[int]) -> float:
    """The paper's score: civilians alive + average health proportion.

    >>> round(paper_score([10000] * 7 + [0, 0]), 3)
    7.778
    """
    values = [max(0, int(h)) for h in hps]
    if not values:
        return 0.0
    alive = sum(1 for h in values if h > 0)
    return alive + sum(values) / (MAX_HP * len(values))


def scores_of(hps: Iterable[int]) -> Scores:
    """Both scores at once.

    >>> s = scores_of([5000, 0])
    >>> s.civilians_alive, s.hp_sum, round(s.paper, 2)
    (1, 5000, 1.25)
    """
    values = [max(0, int(h)) for h in hps]
    return Scores(
        rsl21=rsl21(values),
        paper=paper_score(values),
        civilians_alive=sum(1 for h in values if h > 0),
        civilians=len(values),
        hp_sum=sum(values),
    )
