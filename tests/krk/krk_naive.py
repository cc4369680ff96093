"""A deliberately plain KRK solver sharing no code with pyrelrl, to check the real one against."""

from __future__ import annotations

Sq = tuple[int, int]
Placement = tuple[Sq, Sq, Sq]


def adjacent(a: Sq, b: Sq) -> bool:
    return max(abs(a[0] - b[0]), abs(a[1] - b[1])) <= 1


def rook_hits(rook: Sq, target: Sq, blocker: Sq) -> bool:
    if rook == target:
        return False
    if rook[0] == target[0]:
        lo, hi = sorted((rook[1], target[1]))
        return not (blocker[0] == rook[0] and lo < blocker[1] < hi)
    if rook[1] == target[1]:
        lo, hi = sorted((rook[0], target[0]))
        return not (blocker[1] == rook[1] and lo < blocker[0] < hi)
    return False


def placements(n: int) -> list[Placement]:
    sqs = [(f, r) for f in range(n) for r in range(n)]
    return [(a, b, c) for a in sqs for b in sqs for c in sqs]


def legal(p: Placement, stm: str) -> bool:
    wk, wr, bk = p
    if len({wk, wr, bk}) < 3 or adjacent(wk, bk):
        return False
    return stm == "b" or not rook_hits(wr, bk, wk)


def white_successors(n: int, p: Placement) -> list[Placement]:
    wk, wr, bk = p
    out = []
    for df in (-1, 0, 1):
        for dr in (-1, 0, 1):
            t = (wk[0] + df, wk[1] + dr)
            if (df or dr) and 0 <= t[0] < n and 0 <= t[1] < n and t != wr and not adjacent(t, bk):
                out.append((t, wr, bk))
    for df, dr in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        t = (wr[0] + df, wr[1] + dr)
        while 0 <= t[0] < n and 0 <= t[1] < n and t not in (wk, bk):
            out.append((wk, t, bk))
            t = (t[0] + df, t[1] + dr)
    return out


def black_successors(n: int, p: Placement) -> tuple[list[Placement], bool]:
    """Non-capturing successors, and whether black can take the rook."""
    wk, wr, bk = p
    out, capture = [], False
    for df in (-1, 0, 1):
        for dr in (-1, 0, 1):
            t = (bk[0] + df, bk[1] + dr)
            if not (df or dr) or not (0 <= t[0] < n and 0 <= t[1] < n) or adjacent(t, wk):
                continue
            if t == wr:
                capture = True
            elif not rook_hits(wr, t, wk):
                out.append((wk, wr, t))
    return out, capture


def solve(n: int) -> tuple[dict[Placement, int | None], dict[Placement, int | None]]:
    """dtm (None = draw) of every legal placement, white to move and black to move."""
    all_p = placements(n)
    wsucc = {p: white_successors(n, p) for p in all_p if legal(p, "w")}
    bsucc = {p: black_successors(n, p) for p in all_p if legal(p, "b")}
    wval: dict[Placement, int | None] = {}
    bval: dict[Placement, int | None] = {}
    for p, (succ, capture) in bsucc.items():
        if not succ and not capture and rook_hits(p[1], p[2], p[0]):
            bval[p] = 0
    k = 0
    changed = True
    while changed:
        k += 1
        changed = False
        for p, succ in wsucc.items():
            if p not in wval and any(bval.get(q) == k - 1 for q in succ):
                wval[p] = k
                changed = True
        for p, (succ, capture) in bsucc.items():
            if p not in bval and succ and not capture and all(q in wval for q in succ):
                bval[p] = max(wval[q] for q in succ)  # type: ignore[type-var]
                changed = True
    for p in wsucc:
        wval.setdefault(p, None)
    for p in bsucc:
        bval.setdefault(p, None)
    return wval, bval
