"""A small Hypothesis strategy of valid task structures, for the writer's round trips.

Built valid, not filtered (STYLE.md): the tree by drawing a parent for each new
node, NLEs only from an earlier node to a later one (so enables never cycle),
densities and probabilities from integer weights, time windows that always
intersect. It covers every form and field the writer knows, including attributes,
unknown forms and the writer's awkward values (labels that need quoting, floats
such as 0.1 and 1e-07, negative qualities).
"""

from __future__ import annotations

import string

from hypothesis import strategies as st

from taems.model import (
    NLE,
    QAFS,
    Agent,
    Attribute,
    Commitment,
    Criteria,
    Distribution,
    Method,
    Outcome,
    Resource,
    Symbol,
    Task,
    TaskStructure,
    UnknownForm,
)
from taems.writer import symbol

_SYMBOL_CHARS = string.ascii_letters + string.digits + "_-#.[]"

# Labels: mostly plain symbols; sometimes ones the writer must quote.
labels = st.one_of(
    st.text(string.ascii_letters, min_size=1, max_size=1).flatmap(
        lambda first: st.text(_SYMBOL_CHARS, max_size=8).map(lambda rest: first + rest)
    ),
    st.sampled_from(["two words", 'say "hi"', "back\\slash", "12", "-3", "1e5", "ünïcode"]),
)

# Numbers that must re-read exactly: integers, awkward floats, large and tiny ones.
numbers = st.one_of(
    st.integers(-1000, 1000).map(float),
    st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
    st.sampled_from([0.1, 1e-07, 2.5e-12, 1e20, 123456789.125, -0.0]),
)
nonnegative = st.one_of(
    st.integers(0, 1000).map(float),
    st.floats(0, 1e6, allow_nan=False, allow_infinity=False),
)
times = st.one_of(st.integers(0, 100), st.integers(0, 100).map(float))


@st.composite
def distributions(draw: st.DrawFn, values: st.SearchStrategy[float] = numbers) -> Distribution:
    """A distribution whose probabilities come from integer weights (they sum to 1
    within float rounding, far inside the validator's 1e-6)."""
    vs = draw(st.lists(values, min_size=1, max_size=4, unique=True))
    ws = draw(st.lists(st.integers(1, 9), min_size=len(vs), max_size=len(vs)))
    total = sum(ws)
    return Distribution(vs, [w / total for w in ws])


# Names in head position (outcomes, attribute keys) must be bare symbols.
heads = labels.filter(lambda x: symbol(x) == x)

atoms = st.one_of(
    st.integers(-10**6, 10**6),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(string.ascii_letters + string.digits + string.punctuation + " ", max_size=8),
    labels.filter(lambda x: x.isascii()).map(Symbol),
)
values = st.recursive(atoms, lambda inner: st.lists(inner, max_size=3).map(tuple), max_leaves=6)


@st.composite
def attributes(draw: st.DrawFn) -> tuple[Attribute, ...]:
    keys = draw(st.lists(heads, max_size=3, unique=True))
    out = []
    for k in keys:
        typ = draw(st.sampled_from([None, "Integer", "Float", "String", "Vector"]))
        out.append(Attribute(k, draw(values), typ))
    return tuple(out)


@st.composite
def outcomes(draw: st.DrawFn) -> tuple[Outcome, ...]:
    n = draw(st.integers(1, 3))
    names = draw(st.lists(heads, min_size=n, max_size=n, unique=True))
    ws = draw(st.lists(st.integers(1, 9), min_size=n, max_size=n))
    out = []
    for name, w in zip(names, ws):
        out.append(
            Outcome(
                name=name,
                density=w / sum(ws),
                quality=draw(distributions()),
                duration=draw(distributions(nonnegative)),
                cost=draw(st.one_of(st.just(Distribution.point(0.0)), distributions())),
                attributes=draw(st.one_of(st.just(()), attributes())),
            )
        )
    return tuple(out)


@st.composite
def task_structures(draw: st.DrawFn, max_nodes: int = 8) -> TaskStructure:
    """A valid structure with a task group, tasks, methods, NLEs, resources,
    commitments, criteria, attributes and unknown forms."""
    n_agents = draw(st.integers(0, 3))
    agents = [f"Agent{i}" for i in range(n_agents)]
    forms: list = [Agent(a, draw(attributes())) for a in agents]

    n = draw(st.integers(1, max_nodes))
    names = draw(st.lists(labels, min_size=n + 2, max_size=n + 2, unique=True))
    root, node_names, resource_names = names[0], names[1 : n + 1], names[n + 1 :]
    # Which nodes are tasks: the root is; each other node is a task or a method.
    kinds = ["task"] + [draw(st.sampled_from(["task", "method"])) for _ in node_names]
    all_nodes = [root, *node_names]
    parent: dict[str, str] = {}
    for i, name in enumerate(node_names, start=1):
        tasks_before = [all_nodes[j] for j in range(i) if kinds[j] == "task"]
        parent[name] = draw(st.sampled_from(tasks_before))
    # Each link is written on the parent's side, the child's side, or both.
    side = {name: draw(st.sampled_from(["sub", "super", "both"])) for name in node_names}

    def window() -> tuple[float | None, float | None]:
        est = draw(st.one_of(st.none(), st.integers(0, 10)))
        dl = draw(st.one_of(st.none(), st.integers(200, 400)))
        return est, dl

    for i, name in enumerate(all_nodes):
        est, dl = window()
        agent = draw(st.sampled_from(agents)) if agents else None
        attrs = draw(attributes())
        supers = (parent[name],) if name in parent and side[name] != "sub" else ()
        if kinds[i] == "task":
            # The parent lists every child or none (else the sides disagree, E206); it
            # must list them when some child does not name it.
            kids = tuple(c for c in node_names if parent.get(c) == name)
            listed = kids if any(side[c] != "super" for c in kids) else ()
            forms.append(
                Task(
                    name,
                    agent=draw(st.one_of(st.none(), st.just(agent))) if agent else None,
                    supertasks=supers,
                    subtasks=listed,
                    qaf=draw(st.sampled_from(QAFS)),
                    is_group=i == 0 and draw(st.booleans()),
                    earliest_start_time=est,
                    deadline=dl,
                    arrival_time=draw(st.one_of(st.none(), times)),
                    attributes=attrs,
                )
            )
        else:
            forms.append(
                Method(
                    name,
                    agent=agent,
                    supertasks=supers,
                    outcomes=draw(outcomes()),
                    earliest_start_time=est,
                    deadline=dl,
                    attributes=attrs,
                )
            )
    for name in resource_names:
        forms.append(
            Resource(
                name,
                consumable=draw(st.booleans()),
                state=draw(numbers),
                depleted_at=draw(numbers),
                overloaded_at=draw(st.one_of(st.just(float("inf")), numbers)),
                attributes=draw(attributes()),
            )
        )
    nle_names = iter(draw(st.lists(labels, min_size=6, max_size=6, unique=True)))
    for _ in range(draw(st.integers(0, 3))):
        if len(all_nodes) < 2:
            break
        i = draw(st.integers(0, len(all_nodes) - 2))
        j = draw(st.integers(i + 1, len(all_nodes) - 1))
        # From an earlier node to a later one: a parent comes before its children, so
        # enables and tree edges all point forward and can never form a cycle.
        kind = draw(st.sampled_from(["enables", "disables", "facilitates", "hinders"]))
        powers = kind in ("facilitates", "hinders")
        forms.append(
            NLE(
                kind,
                next(nle_names),
                all_nodes[i],
                all_nodes[j],
                delay=draw(st.one_of(st.none(), distributions(nonnegative))),
                quality_power=draw(distributions()) if powers else None,
                duration_power=draw(st.one_of(st.none(), distributions())) if powers else None,
                cost_power=draw(st.one_of(st.none(), distributions())) if powers else None,
                attributes=draw(attributes()),
            )
        )
    for res in resource_names:
        node = draw(st.sampled_from(all_nodes))
        kind = draw(st.sampled_from(["limits", "consumes", "produces"]))
        source, target = (res, node) if kind == "limits" else (node, res)
        forms.append(
            NLE(
                kind,
                next(nle_names),
                source,
                target,
                quality_power=draw(distributions()) if kind == "limits" else None,
                amount=None if kind == "limits" else draw(distributions()),
                model=draw(st.sampled_from([None, "per_time_unit", "duration_independent"])),
            )
        )
    if draw(st.booleans()):
        forms.append(
            Commitment(
                draw(labels),
                type=draw(st.sampled_from(["do", "dont", "deadline"])),
                from_agent=agents[0] if agents else None,
                to_agent=agents[-1] if agents else None,
                tasks=tuple(draw(st.lists(st.sampled_from(all_nodes), min_size=1, max_size=3, unique=True))),
                importance=draw(st.one_of(st.none(), nonnegative)),
                minimum_quality=draw(st.one_of(st.none(), nonnegative)),
                earliest_start_time=draw(st.one_of(st.none(), times)),
                deadline=draw(st.one_of(st.none(), times)),
                dont_interval_start=draw(st.one_of(st.none(), times)),
                dont_interval_end=draw(st.one_of(st.none(), times)),
            )
        )
    if draw(st.booleans()):
        sliders = draw(
            st.lists(
                st.sampled_from(
                    [
                        "goodness_quality_slider",
                        "goodness_cost_slider",
                        "goodness_duration_slider",
                        "quality_threshold",
                        "duration_limit",
                        "meta_goodness_slider",
                    ]
                ),
                unique=True,
                max_size=4,
            )
        )
        forms.append(
            Criteria(
                tuple((s, draw(nonnegative)) for s in sliders),
                label=draw(st.one_of(st.none(), labels)),
                attributes=draw(st.one_of(st.just(()), attributes())),
            )
        )
    if draw(st.booleans()):
        body = draw(st.lists(st.lists(values, min_size=1, max_size=3).map(tuple), max_size=3))
        forms.append(UnknownForm("spec_newtaems", tuple(body)))
    # Shuffle the definition order: the writer must keep whatever order it is given.
    order = draw(st.permutations(range(len(forms))))
    forms = [forms[k] for k in order]
    version = draw(st.one_of(st.none(), st.sampled_from(["V2_0", "1.1", 'odd "v"'])))
    return TaskStructure(tuple(forms), version=version)

