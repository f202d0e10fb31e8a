"""Zero sets as packed bitsets, and the adjacency test of the double description method.

Each ray of the double description carries its zero set Z(r) (the inserted rows it lies on) as
a row of uint64 words: bit k of word k // 64 is row k in insertion order. Intersections and
counts are then word-wise AND and popcount, whatever the number of rows.

Adjacency (Fukuda & Prodon 1996, Props. 7-8): r+ and r- are adjacent in the current cone iff
they share at least dim - 2 zero rows and either

- combinatorially: no third ray's zero set contains Z(r+) & Z(r-) (exact on the exact zero
  sets; it costs pairs x rays x words word operations, on zero sets repacked onto the rows
  that can matter, see :func:`adjacent_pairs`), or
- algebraically: the common rows have rank dim - 2 (used when the combinatorial test would be
  large; the rank is certified by eigenvalue / singular value gaps, and pairs whose rank is
  numerically unclear go back to the combinatorial test).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse

__all__ = ["adjacent_pairs", "mark_row", "unpack_zero_sets", "word_count"]

_BLOCK = 1 << 20  # words handled at once by one array expression (8 MiB)
_DIRECT_COMBINATORIAL = 1 << 23  # pairs x rays x words up to which the exact test runs alone
_DENSE_GRAM = 200_000  # common-row masks up to this many entries use a dense product
# Third-smallest eigenvalue of a common-row Gram matrix (rows at unit norm), relative to its
# largest: above _RANK_POSITIVE (a relative singular value > 1e-4) the rank is certainly
# dim - 2. Gram eigenvalues cannot certify a rank deficiency (their error is ~1e-16 |S|), so
# the other pairs go to an SVD of the rows, which can (thresholds on sigma / sigma_max).
_RANK_POSITIVE = 1e-8
_SVD_POSITIVE = 1e-10
_SVD_ZERO = 1e-13


def word_count(n_rows: int) -> int:
    """Number of uint64 words that hold a zero set over `n_rows` rows."""
    return max(1, (n_rows + 63) // 64)


def mark_row(words: np.ndarray, rays: np.ndarray | slice, row: int) -> None:
    """Add inserted row `row` to the zero sets of `rays` (indices into `words`), in place."""
    words[rays, row >> 6] |= np.uint64(1 << (row & 63))


def unpack_zero_sets(words: np.ndarray, n_rows: int) -> np.ndarray:
    """Boolean zero sets, shape (r, n_rows), from packed words (r, w)."""
    octets = np.ascontiguousarray(words, dtype="<u8").view(np.uint8)
    return np.unpackbits(octets, axis=1, count=n_rows, bitorder="little").astype(bool)


_SHIFTS = np.arange(64, dtype=np.uint64)
_POWERS = np.left_shift(np.uint64(1), _SHIFTS)


def _count(words: np.ndarray) -> np.ndarray:
    """Set bits along the last axis of a word array."""
    counts = np.bitwise_count(words)
    return counts[..., 0] if counts.shape[-1] == 1 else counts.sum(axis=-1, dtype=np.int32)


def _columns(union: np.ndarray) -> np.ndarray:
    """Positions of the set bits of one packed zero set (w,), ascending."""
    octets = np.ascontiguousarray(union, dtype="<u8").view(np.uint8)
    return np.unpackbits(octets, bitorder="little").nonzero()[0]


def _compress(words: np.ndarray, columns: np.ndarray) -> np.ndarray:
    """Zero sets restricted to the rows `columns` and repacked: bit k is row columns[k]."""
    bits = (words.take(columns >> 6, axis=1) >> (columns & 63).astype(np.uint64)) & np.uint64(1)
    n_out = word_count(columns.size)
    if n_out > 1:
        padded = np.zeros((words.shape[0], 64 * n_out), dtype=np.uint64)
        padded[:, : columns.size] = bits
        return (padded.reshape(-1, n_out, 64) << _SHIFTS).sum(axis=2, dtype=np.uint64)
    return (bits @ _POWERS[: columns.size])[:, None]  # distinct powers of two: an exact OR


def _candidates(zp: np.ndarray, zn: np.ndarray, need: int) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i, j) with |zp_i & zn_j| >= need, in row-major order."""
    step = max(1, _BLOCK // max(1, zn.size))
    if zn.shape[1] == 1 and zp.shape[0] <= step:  # the common case: one word, one block
        return (np.bitwise_count(zp[:, 0, None] & zn[None, :, 0]) >= need).nonzero()
    ip_parts, jn_parts = [np.zeros(0, dtype=np.intp)], [np.zeros(0, dtype=np.intp)]
    for start in range(0, zp.shape[0], step):
        ip, jn = np.nonzero(_count(zp[start : start + step, None, :] & zn[None, :, :]) >= need)
        ip_parts.append(ip + start)
        jn_parts.append(jn)
    return np.concatenate(ip_parts), np.concatenate(jn_parts)


def _no_third_ray_contains(common: np.ndarray, words: np.ndarray) -> np.ndarray:
    """The exact combinatorial test: only the pair's own two rays contain the common set."""
    step = max(1, _BLOCK // max(1, words.size))
    if words.shape[1] == 1 and common.shape[0] <= step:  # the common case
        block = common[:, 0, None]
        return np.add.reduce((words[None, :, 0] & block) == block, axis=1, dtype=np.intp) == 2
    out = np.empty(common.shape[0], dtype=bool)
    for start in range(0, common.shape[0], step):
        block = common[start : start + step, None, :]
        inside = ((words[None, :, :] & block) == block).all(axis=-1)
        out[start : start + step] = np.add.reduce(inside, axis=1, dtype=np.intp) == 2
    return out


def adjacent_pairs(words: np.ndarray, values: np.ndarray, neg: np.ndarray, dim: int,
                   work: np.ndarray, outer: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the adjacent (r+, r-) ray pairs of the current cone and their common zero sets.

    Every common set Z(r+) & Z(r-) lies in the union U of the zero sets of the rays r-, so
    only rays with >= dim - 2 zero rows in U take part, and their zero sets are restricted to
    U and repacked (U is small: the rays cut off by one row share most of their rows).

    Args:
        words: packed zero sets of all current rays over the inserted rows, shape (r, w).
        values: the rays' scaled products with the new row (> 0 inside, < 0 cut off, 0 on it).
        neg: indices of the rays cut off (values < 0), not empty.
        dim: dimension of the cone.
        work: the inserted rows (unit norm), in insertion order, shape (k, dim).
        outer: their flattened outer products w_j w_j^T, shape (k, dim * dim).

    Returns:
        Ray indices (into ``words``) of each adjacent pair's r+ and r-, and the packed common
        zero set Z(r+) & Z(r-) of each pair.
    """
    if dim <= 2:  # every pair is adjacent (a pointed cone of dim <= 2 has <= 2 extreme rays)
        pos = np.flatnonzero(values > 0.0)
        ip, jn = np.nonzero(np.ones((pos.size, neg.size), dtype=bool))
        return pos[ip], neg[jn], words[pos[ip]] & words[neg[jn]]
    need = dim - 2
    union = np.bitwise_or.reduce(words.take(neg, axis=0), axis=0)
    live = union.nonzero()[0]  # the words that hold a row of U
    if live.size == 1:
        inside = np.bitwise_count(words[:, live[0]] & union[live[0]])
    else:
        inside = _count(words.take(live, axis=1) & union.take(live))
    taking = (inside >= need).nonzero()[0]  # includes every r-
    if live.size == 1:  # U already lies in one word
        compact = words[:, live[0]].take(taking)[:, None] & union[live[0]]
    else:
        compact = _compress(words.take(taking, axis=0), _columns(union))
    side = values[taking]
    pos_c = (side > 0.0).nonzero()[0]
    neg_c = (side < 0.0).nonzero()[0]
    ip, jn = _candidates(compact.take(pos_c, axis=0), compact.take(neg_c, axis=0), need)
    pos_c, neg_c = pos_c[ip], neg_c[jn]
    if ip.size == 0 or ip.size * compact.size <= _DIRECT_COMBINATORIAL:
        common = compact.take(pos_c, axis=0) & compact.take(neg_c, axis=0)
        keep = _no_third_ray_contains(common, compact)
        pos, neg = taking[pos_c[keep]], taking[neg_c[keep]]
        return pos, neg, words.take(pos, axis=0) & words.take(neg, axis=0)
    pos, neg = taking[pos_c], taking[neg_c]
    common = words[pos] & words[neg]
    keep = _algebraic_test(common, compact, compact[pos_c] & compact[neg_c], work, outer, dim)
    return pos[keep], neg[keep], common[keep]


def _algebraic_test(common: np.ndarray, others: np.ndarray, compact: np.ndarray,
                    work: np.ndarray, outer: np.ndarray, dim: int) -> np.ndarray:
    """Adjacency by rank: eigenvalues of the common rows' Gram matrix, then an SVD of the rows.

    The Gram matrix sum_{j in common} w_j w_j^T certifies rank dim - 2 when its third-smallest
    eigenvalue is clearly positive; the other pairs go to :func:`_rank_by_svd`. ``common``
    holds the pairs' common zero sets over all rows, ``compact`` the same restricted as
    ``others`` (the zero sets of the rays that may contain them) for the combinatorial test.
    """
    n_rows = work.shape[0]
    keep = np.zeros(common.shape[0], dtype=bool)
    step = max(1, _DENSE_GRAM // max(1, n_rows))
    unsure_idx: list[np.ndarray] = []
    for start in range(0, common.shape[0], step):
        mask = unpack_zero_sets(common[start : start + step], n_rows)
        if mask.size <= _DENSE_GRAM:
            gram = mask.astype(float) @ outer
        else:
            gram = scipy.sparse.csr_matrix(mask, dtype=float) @ outer
        eig = np.linalg.eigvalsh(gram.reshape(-1, dim, dim))
        level = eig[:, 2] / np.maximum(1.0, eig[:, -1])  # rank >= dim - 2 iff eig[2] > 0
        keep[start : start + step] = level > _RANK_POSITIVE  # eigenvalue error ~1e-16 |S|
        unsure = np.flatnonzero(level <= _RANK_POSITIVE) + start
        if unsure.size:
            unsure_idx.append(unsure)
    if unsure_idx:
        idx = np.concatenate(unsure_idx)
        keep[idx] = _rank_by_svd(common[idx], others, compact[idx], work, dim)
    return keep


def _rank_by_svd(common: np.ndarray, others: np.ndarray, compact: np.ndarray, work: np.ndarray,
                 dim: int) -> np.ndarray:
    """Adjacency of pairs the Gram test could not certify: SVD of the common rows themselves.

    Singular values carry an absolute error of ~1e-16, so sigma_{dim-2} / sigma_1 above
    _SVD_POSITIVE certifies rank dim - 2 (adjacent) and below _SVD_ZERO certifies rank < dim - 2
    (not adjacent). The rare pairs in between get the exact combinatorial test.
    """
    n_rows = work.shape[0]
    result = np.zeros(common.shape[0], dtype=bool)
    step = max(1, _DENSE_GRAM // max(1, n_rows))
    for start in range(0, common.shape[0], step):
        block = unpack_zero_sets(common[start : start + step], n_rows)
        sizes = block.sum(axis=1)
        stack = np.zeros((block.shape[0], max(int(sizes.max()), dim), dim))
        pair_idx, row_idx = np.nonzero(block)
        slot = np.arange(pair_idx.size) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        stack[pair_idx, slot] = work[row_idx]
        sigma = np.linalg.svd(stack, compute_uv=False)
        level = sigma[:, dim - 3] / np.maximum(sigma[:, 0], 1e-300)
        adjacent = level > _SVD_POSITIVE
        unclear = np.flatnonzero((level >= _SVD_ZERO) & ~adjacent)
        if unclear.size:
            adjacent[unclear] = _no_third_ray_contains(compact[start + unclear], others)
        result[start : start + block.shape[0]] = adjacent
    return result
