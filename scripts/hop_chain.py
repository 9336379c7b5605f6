#!/usr/bin/env python3
"""The hop chain of a lockstep step from LAMAS_HOP_TRACE files (common/net/hop_trace.hpp).

Usage: LAMAS_HOP_TRACE=DIR lamas launch --mode lockstep ...; scripts/hop_chain.py DIR
       LAMAS_HOP_TRACE=DIR lamas launch --mode async ...;    scripts/hop_chain.py --async DIR
Prints, per segment of step t -> t+1, the median and p90 in microseconds over the run's steps:
the referee's Transition(t) out, the agents' batches, the store's apply and shards (t+1), the
agents' actions (t+1) back at the referee. A hop is one process's write to another's take; the
hand-off rows are each sample's arrival on DDS's receive thread to the service's take of it.
Async (--max-staleness 0): shards carry no step, so each step's shard is the store's first one
sent after the last agent sent its batch of the step before (what the agents wait for)."""
import bisect, collections, glob, statistics, sys


def load(directory):
    roles = {}
    for path in glob.glob(directory + "/*.tsv"):
        with open(path) as f:
            role = f.readline()[2:].strip()
            first = collections.defaultdict(list)
            for line in f:
                ns, event, topic, step = line.split("\t")
                first[(event, topic, int(step))].append(int(ns))
        roles[role] = first
    return roles


def max_of(values):
    return None if any(v is None for v in values) else max(values)


def the_roles(roles):
    """The referee's, the store's and the agents' (in name order) traces."""
    ref = next(v for k, v in roles.items() if k.startswith("lamas-referee"))
    store = next(v for k, v in roles.items() if k.startswith("lamas-store"))
    agents = [v for k, v in sorted(roles.items()) if k.startswith("lamas-agent")]
    return ref, store, agents


def print_segments(seg):
    print("%-60s %8s %8s %6s" % ("segment", "p50 us", "p90 us", "n"))
    for name in seg:
        v = sorted(seg[name])
        print("%-60s %8.0f %8.0f %6d" % (name, statistics.median(v), v[int(0.9 * (len(v) - 1))], len(v)))


def async_chain(roles):
    """Step t -> t+1 of an async run at --max-staleness 0: Tick(t) out, the agents' batches of
    step t-1, the store's next shard, the agents' actions of step t, Tick(t+1) out."""
    def times(d, event, topic):
        return sorted(ns for (e, t, _), v in d.items() if e == event and t == topic for ns in v)

    def by_step(d, event, topic):
        return {s: min(v) for (e, t, s), v in d.items() if e == event and t == topic}

    ref, store, agents = the_roles(roles)
    tick = by_step(ref, "send", "tick")
    took_action = {s: max(v) for (e, t, s), v in ref.items() if e == "take" and t == "action"}
    shard_send, shard_wrote = times(store, "send", "shard"), times(store, "write", "shard")
    store_batches = times(store, "take", "reinforcement")
    a_tick = [by_step(a, "take", "tick") for a in agents]
    a_batch = [by_step(a, "send", "reinforcement") for a in agents]
    a_action = [by_step(a, "send", "action") for a in agents]
    a_shard = [times(a, "take", "shard") for a in agents]
    seg = collections.defaultdict(list)
    us = lambda a, b: (b - a) / 1000.0
    steps = sorted(tick)
    for t in steps[2:-2]:
        try:
            batch = max(b[t - 1] for b in a_batch)
            i = bisect.bisect_left(shard_send, batch)
            g = {
                "tick": tick[t], "a_tick": max(a[t] for a in a_tick), "batch": batch,
                "s_batch": store_batches[bisect.bisect_left(store_batches, batch)],
                "shard": shard_send[i], "shard_wrote": shard_wrote[i],
                "a_shard": max(a[bisect.bisect_left(a, shard_send[i])] for a in a_shard),
                "action": max(a[t] for a in a_action), "r_action": took_action[t], "tick2": tick[t + 1],
            }
        except (KeyError, IndexError):
            continue
        chain = [
            ("1 hop  referee sends Tick(t) -> last agent takes it", "tick", "a_tick"),
            ("2 hop  last agent sends batch(t-1) -> store takes a batch", "batch", "s_batch"),
            ("3 store: that batch -> sends the next shard", "s_batch", "shard"),
            ("3' store: shard write", "shard", "shard_wrote"),
            ("4 hop  store sends the shard -> last agent takes it", "shard", "a_shard"),
            ("5 agent: shard taken -> sends action(t) (last agent)", "a_shard", "action"),
            ("6 hop  last agent sends action(t) -> referee takes the last", "action", "r_action"),
            ("7 referee: last action -> sends Tick(t+1) (Transition first)", "r_action", "tick2"),
            ("= step: referee sends Tick(t) -> Tick(t+1)", "tick", "tick2"),
        ]
        for name, a, b in chain:
            seg[name].append(us(g[a], g[b]))
    print_segments(seg)


def main():
    args = sys.argv[1:]
    if args and args[0] == "--async":
        async_chain(load(args[1]))
        return
    roles = load(args[0])
    ref, store, agents = the_roles(roles)
    walkers = [v for k, v in sorted(roles.items()) if "walker" in k]
    steps = sorted(s for (e, t, s) in ref if e == "write" and t == "transition")
    seg = collections.defaultdict(list)

    def at(d, event, topic, step, pick=min):
        v = d.get((event, topic, step))
        return pick(v) if v else None

    us = lambda a, b: (b - a) / 1000.0
    for t in steps[1:-1]:
        g = {}
        g["r_send_tr"] = at(ref, "send", "transition", t)
        g["r_wrote_tick"] = at(ref, "write", "tick", t + 1)
        g["a_take_tr"] = max_of([at(a, "take", "transition", t) for a in agents])
        g["a_send_batch"] = max_of([at(a, "send", "reinforcement", t) for a in agents])
        g["a_wrote_batch"] = max_of([at(a, "write", "reinforcement", t) for a in agents])
        g["s_last_batch"] = at(store, "take", "reinforcement", t, max)
        g["s_take_tr"] = at(store, "take", "transition", t)
        g["s_send_shard"] = at(store, "send", "shard", t + 1)
        g["s_wrote_shard"] = at(store, "write", "shard", t + 1)
        g["a_take_shard"] = max_of([at(a, "take", "shard", t + 1) for a in agents])
        g["a_take_tick"] = max_of([at(a, "take", "tick", t + 1) for a in agents])
        g["a_send_act"] = max_of([at(a, "send", "action", t + 1) for a in agents])
        g["r_take_act"] = at(ref, "take", "action", t + 1, max)
        g["r_send_tr2"] = at(ref, "send", "transition", t + 1)
        g["w_take_shard"] = max_of([at(w, "take", "shard", t + 1) for w in walkers])
        if any(v is None for v in g.values()):
            continue
        s_in = max(g["s_last_batch"], g["s_take_tr"])
        chain = [
            ("1 hop  referee sends Transition(t) -> last agent takes it", g["r_send_tr"], g["a_take_tr"]),
            ("1' referee writes Transition(t) + Tick(t+1) (in the referee)", g["r_send_tr"], g["r_wrote_tick"]),
            ("2 agent: takes Transition -> sends batch (last agent)", g["a_take_tr"], g["a_send_batch"]),
            ("2' agent: batch write (last agent)", g["a_send_batch"], g["a_wrote_batch"]),
            ("3 hop  last agent sends batch -> store takes the last input", g["a_send_batch"], s_in),
            ("4 store: last input -> sends shard(t+1) (apply, checkpoint)", s_in, g["s_send_shard"]),
            ("4' store: shard write", g["s_send_shard"], g["s_wrote_shard"]),
            ("5 hop  store sends shard(t+1) -> last agent takes it", g["s_send_shard"], g["a_take_shard"]),
            ("5' hop store sends shard(t+1) -> last walker takes it", g["s_send_shard"], g["w_take_shard"]),
            # The agent answers Tick(t+1) from version t, before shard(t+1) (docs/protocol.md).
            ("6 agent: takes Tick(t+1) -> sends action(t+1) (last agent)", g["a_take_tick"], g["a_send_act"]),
            ("7 hop  last agent sends action -> referee takes the last", g["a_send_act"], g["r_take_act"]),
            ("8 referee: last action -> sends Transition(t+1)", g["r_take_act"], g["r_send_tr2"]),
            ("= step: referee sends Transition(t) -> Transition(t+1)", g["r_send_tr"], g["r_send_tr2"]),
            ("= agent round trip: sends Tick(t+1) -> takes the last action", g["r_send_tr"], g["r_take_act"]),
        ]
        for name, a, b in chain:
            seg[name].append(us(a, b))
    ck = store.get(("checkpoint", "-", 0), [])
    done = store.get(("checkpointed", "-", 0), [])
    if ck and len(ck) == len(done):
        seg["  store checkpoint (each)"] = [us(a, b) for a, b in zip(ck, done)]
    # The hand-off from DDS's receive thread (arrive) to the service's thread (take), per topic.
    for d in roles.values():
        arrived = {k[1:]: v for k, v in d.items() if k[0] == "arrive"}
        for (topic, step), times in arrived.items():
            taken = d.get(("take", topic, step))
            if taken:
                seg["  hand-off, receive thread -> service thread: " + topic].append(us(min(times), min(taken)))
    print_segments(seg)


if __name__ == "__main__":
    main()
