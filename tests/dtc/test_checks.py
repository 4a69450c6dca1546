"""Regression tests: ``taems.dtc.schedule`` output passes ``taems.testing.check_schedule``.

The three rule breaks found by the checks (docs/notes/viz-requests.md), each on the
smallest structure Hypothesis shrank it to, then a property over generated structures.
"""

from __future__ import annotations

from hypothesis import HealthCheck, Phase, given, settings

import taems
from taems.dtc import schedule
from taems.model import NLE, Distribution, Method, Outcome, Task, TaskStructure
from taems.strategies import task_structures
from taems.testing import check_schedule, schedule_problems


def _m(label: str, parent: str, duration: float = 1, quality: float = 5) -> Method:
    return Method(label, agent="A", supertasks=(parent,),
                  outcomes=(Outcome.certain(quality=quality, duration=duration),))


def _all_sound(s: TaskStructure) -> list:
    found = schedule(s, alternatives=None)
    for sched in found:
        check_schedule(s, sched)
    return found


def test_a_method_that_cannot_make_its_deadline_is_dropped() -> None:
    # T0 (q_max, deadline 1) over M0 and M1, both of duration 1 on one agent: whichever
    # runs second starts at 1 and cannot finish by 1
    s = TaskStructure(forms=(Task("T0", qaf="q_max", subtasks=("M0", "M1"), deadline=1),
                             _m("M0", "T0"), _m("M1", "T0")))
    found = _all_sound(s)
    assert found
    for x in found:  # the {M0, M1} alternative keeps one of them (the other is dropped)
        assert len(x.methods) == 1 and x.expected_quality == 5
        assert set(x.dropped) <= {"M0", "M1"} - set(x.methods)


def test_a_disabled_method_runs_before_its_disabler() -> None:
    s = TaskStructure(forms=(Task("T0", qaf="q_min", subtasks=("M0", "M1")),
                             _m("M0", "T0"), _m("M1", "T0", duration=3),
                             NLE("disables", "N", "M0", "M1")))
    (best, *_) = _all_sound(s)
    assert best.methods == ("M1", "M0")
    assert best.expected_quality == 5


# shrunk by Hypothesis: M0 enables M3 (delay 2) and disables it (delay 1 or 2), so M3
# is disabled in most outcomes; its expected start is after its disabler is active
# (it runs only in outcomes where it starts first: see the taems.dtc.schedule module docs)
DISABLED_AND_ENABLED = """
(spec_agent
  (label A0)
)
(spec_task
  (label T0)
  (subtasks M0 M1 M2 M3)
  (qaf q_min)
)
(spec_method
  (label M0)
  (agent A0)
  (supertasks T0)
  (outcomes
    (o0
      (density 1)
      (quality_distribution 0 0.3333333333333333 1 0.3333333333333333 2 0.3333333333333333)
      (duration_distribution 1 0.5 2 0.5)
    )
  )
)
(spec_method
  (label M1)
  (agent A0)
  (supertasks T0)
  (outcomes
    (o0
      (density 1)
      (quality_distribution 0 0.5 1 0.5)
      (duration_distribution 1 0.3333333333333333 2 0.3333333333333333 5 0.3333333333333333)
    )
  )
)
(spec_method
  (label M2)
  (agent A0)
  (supertasks T0)
  (outcomes
    (o0
      (density 1)
      (quality_distribution 1 1)
      (duration_distribution 1 0.3333333333333333 2 0.3333333333333333 3 0.3333333333333333)
    )
  )
)
(spec_method
  (label M3)
  (agent A0)
  (supertasks T0)
  (outcomes
    (o0
      (density 0.5)
      (quality_distribution 0 1)
      (duration_distribution 1 0.3333333333333333 2 0.3333333333333333 3 0.3333333333333333)
    )
    (o1
      (density 0.5)
      (quality_distribution 0 0.5 1 0.5)
      (duration_distribution 1 1)
    )
  )
)
(spec_non_consumable_resource
  (label R0)
  (state 0)
  (depleted_at 0)
  (overloaded_at 1)
)
(spec_facilitates
  (label N0)
  (from M0)
  (to M1)
  (quality_power 0.1 1)
  (duration_power 0.1 1)
  (cost_power 0.1 0.5 0.2 0.5)
)
(spec_disables
  (label N1)
  (from M0)
  (to M3)
  (delay 1 0.5 2 0.5)
)
(spec_facilitates
  (label N2)
  (from M0)
  (to M1)
  (quality_power 0.1 0.5 0.2 0.5)
  (duration_power 0.1 0.5 0.2 0.5)
  (cost_power 0.1 0.5 0.2 0.5)
)
(spec_enables
  (label N3)
  (from M0)
  (to M3)
  (delay 2 1)
)
(spec_enables
  (label N4)
  (from M0)
  (to M2)
  (delay 1 0.5 2 0.5)
)
"""


def test_a_plan_is_not_repaired_into_one_that_earns_nothing() -> None:
    # q_min: without M3 the root earns nothing, so the plan is kept; M3 runs (and the
    # root earns) only in the outcomes where it starts before M0 disables it, which the
    # checks, judging expected times, cannot see
    s = taems.loads(DISABLED_AND_ENABLED)
    found = schedule(s)
    assert found and found[0].expected_quality > 0
    assert {(p.rule, p.method) for p in schedule_problems(s, found[0])} <= {("disables", "M3"), ("enables", "M3")}


# shrunk by Hypothesis: M0 (duration 1 or 2, deadline 1) enables M1 after a delay of 1;
# when M0 takes 2 it misses its deadline, never becomes active, and M1 is skipped at 2,
# so M1's expected start (2) was before M0's expected finish plus the delay (2.5)
ENABLED_WITH_DELAY = """
(spec_agent (label A0))
(spec_task (label T0) (subtasks M0 M1 M2) (qaf q_max))
(spec_method (label M0) (agent A0) (supertasks T0)
  (outcomes (o0 (density 1) (quality_distribution 1 1) (duration_distribution 1 0.5 2 0.5)))
  (deadline 1))
(spec_method (label M1) (agent A0) (supertasks T0)
  (outcomes (o0 (density 0.5) (quality_distribution 0 0.5 1 0.5) (duration_distribution 1 1))
            (o1 (density 0.5) (quality_distribution 0 1) (duration_distribution 1 1))))
(spec_method (label M2) (agent A0) (supertasks T0)
  (outcomes (o0 (density 1) (quality_distribution 0 1) (duration_distribution 1 1))))
(spec_enables (label N0) (from M0) (to M1))
(spec_enables (label N1) (from M0) (to M1) (delay 1 1))
"""


def test_an_enabled_method_never_starts_before_its_enabler_plus_delay() -> None:
    s = taems.loads(ENABLED_WITH_DELAY)
    found = _all_sound(s)
    # {M0, M1}: M1 adds nothing under q_max (it runs only once M0 has quality), so it
    # goes, and the plan is {M0}'s; {M1} alone (no enabler) is no schedule at all
    assert [x.methods for x in found] == [("M0",)] and found[0].expected_quality == 0.5
    for x in found:
        assert not schedule_problems(s, x)
        if "M1" in x.methods:
            i, j = x.methods.index("M0"), x.methods.index("M1")
            assert x.start[j] >= x.finish[i] + 1 - 1e-9


@settings(max_examples=40, deadline=None, database=None, phases=[Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@given(task_structures(max_methods=5))
def test_schedules_of_generated_structures_keep_the_structural_rules(s: TaskStructure) -> None:
    # shape, agent, one-at-a-time and qaf always hold; window, enables and disables may
    # still be flagged where dropping the method would cost expected quality (see the
    # taems.dtc.schedule module docs)
    try:
        found = schedule(s)
    except taems.NoFeasibleSchedule:
        return
    for sched in found:
        for p in schedule_problems(s, sched):
            assert p.rule in ("window", "enables", "disables"), str(p)


def test_a_facilitated_method_that_earns_by_its_deadline_is_kept() -> None:
    # M1 takes 4, 2 when M0 (done at 1) facilitates it fully, so it finishes at 3, by its
    # deadline 3; the window rule's shortest duration counts the facilitation (2)
    s = TaskStructure(forms=(
        Task("T0", qaf="q_sum", subtasks=("M0", "M1")),
        _m("M0", "T0"),
        Method("M1", agent="A", supertasks=("T0",), deadline=3,
               outcomes=(Outcome.certain(quality=5, duration=4),)),
        NLE("facilitates", "F", "M0", "M1", quality_power=Distribution.point(0),
            duration_power=Distribution.point(0.5)),
    ))
    (best, *_) = schedule(s)
    assert best.methods == ("M0", "M1") and best.dropped == ()
    assert best.finish[1] == 3 and best.expected_quality == 10
    assert schedule_problems(s, best) == []
