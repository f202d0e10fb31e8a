"""Zero sets as packed bitsets, and the adjacency test of the double description method.

Each ray of the double description carries its zero set Z(r) (the inserted rows it lies on) as
a row of uint64 words: bit k of word k // 64 is row k in insertion order. Intersections and
counts are then word-wise AND and popcount, whatever the number of rows.

Adjacency (Fukuda & Prodon 1996, Props. 7-8): r+ and r- are adjacent in the current cone iff
they share at least dim - 2 zero rows and either

- combinatorially: no third ray's zero set contains Z(r+) & Z(r-) (exact on the exact zero
  sets; it costs pairs x rays x words word operations), or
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


def mark_row(words: np.ndarray, rays: np.ndarray, row: int) -> None:
    """Add inserted row `row` to the zero sets of `rays` (indices into `words`), in place."""
    words[rays, row >> 6] |= np.uint64(1 << (row & 63))


def unpack_zero_sets(words: np.ndarray, n_rows: int) -> np.ndarray:
    """Boolean zero sets, shape (r, n_rows), from packed words (r, w)."""
    octets = np.ascontiguousarray(words, dtype="<u8").view(np.uint8)
    return np.unpackbits(octets, axis=1, count=n_rows, bitorder="little").astype(bool)


def _meeting(words: np.ndarray, others: np.ndarray, need: int) -> np.ndarray:
    """Indices of the rows of `words` that share >= need bits with the union of `others`.

    A necessary condition, cheap to test, for sharing >= need bits with one of `others`.
    """
    union = np.bitwise_or.reduce(others, axis=0)
    counts = np.bitwise_count(words & union)
    if counts.shape[1] > 1:
        counts = counts.sum(axis=1, dtype=np.int32)
    else:
        counts = counts[:, 0]
    return np.flatnonzero(counts >= need)


def _candidates(zp: np.ndarray, zn: np.ndarray, need: int) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i, j) with |zp_i & zn_j| >= need, in row-major order (one word at a time)."""
    n_neg, n_words = zn.shape
    step = max(1, _BLOCK // max(1, n_neg))
    ip_parts, jn_parts = [], []
    for start in range(0, zp.shape[0], step):
        block = zp[start : start + step]
        counts = np.bitwise_count(block[:, 0, None] & zn[None, :, 0])
        if n_words > 3:  # more than 255 rows: count in uint16
            counts = counts.astype(np.uint16)
        for k in range(1, n_words):
            counts += np.bitwise_count(block[:, k, None] & zn[None, :, k])
        ip, jn = np.nonzero(counts >= need)
        ip_parts.append(ip + start)
        jn_parts.append(jn)
    if len(ip_parts) == 1:
        return ip_parts[0], jn_parts[0]
    empty = np.zeros(0, dtype=np.intp)
    return np.concatenate([empty, *ip_parts]), np.concatenate([empty, *jn_parts])


def _no_third_ray_contains(common: np.ndarray, words: np.ndarray, need: int) -> np.ndarray:
    """The exact combinatorial test: only the pair's own two rays contain the common set.

    Every common set has >= need rows, so only rays meeting their union in >= need rows can
    contain one of them.
    """
    words = words[_meeting(words, common, need)]
    n_rays, n_words = words.shape
    step = max(1, _BLOCK // max(1, n_rays))
    out = np.empty(common.shape[0], dtype=bool)
    for start in range(0, common.shape[0], step):
        block = common[start : start + step]
        inside = (words[None, :, 0] & block[:, 0, None]) == block[:, 0, None]
        for k in range(1, n_words):
            inside &= (words[None, :, k] & block[:, k, None]) == block[:, k, None]
        out[start : start + step] = np.count_nonzero(inside, axis=1) == 2
    return out


def adjacent_pairs(words: np.ndarray, pos: np.ndarray, neg: np.ndarray, dim: int,
                   work: np.ndarray, outer: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the adjacent (pos, neg) ray pairs of the current cone and their common zero sets.

    Args:
        words: packed zero sets of all current rays over the inserted rows, shape (r, w).
        pos: indices of the rays strictly inside the new half-space.
        neg: indices of the rays strictly outside it.
        dim: dimension of the cone.
        work: the inserted rows (unit norm), in insertion order, shape (k, dim).
        outer: their flattened outer products w_j w_j^T, shape (k, dim * dim).

    Returns:
        Ray indices (into ``words``) of each adjacent pair's r+ and r-, and the packed common
        zero set Z(r+) & Z(r-) of each pair.
    """
    if dim <= 2:  # every pair is adjacent (a pointed cone of dim <= 2 has <= 2 extreme rays)
        ip, jn = np.nonzero(np.ones((pos.size, neg.size), dtype=bool))
        return pos[ip], neg[jn], words[pos[ip]] & words[neg[jn]]
    zn = words[neg]
    pos = pos[_meeting(words[pos], zn, dim - 2)]
    zp = words[pos]
    ip, jn = _candidates(zp, zn, dim - 2)
    common = zp[ip] & zn[jn]
    if ip.size == 0:
        return pos[ip], neg[jn], common
    if ip.size * words.size <= _DIRECT_COMBINATORIAL:
        keep = _no_third_ray_contains(common, words, dim - 2)
    else:
        keep = _algebraic_test(common, words, work, outer, dim)
    return pos[ip[keep]], neg[jn[keep]], common[keep]


def _algebraic_test(common: np.ndarray, words: np.ndarray, work: np.ndarray, outer: np.ndarray,
                    dim: int) -> np.ndarray:
    """Adjacency by rank: eigenvalues of the common rows' Gram matrix, then an SVD of the rows.

    The Gram matrix sum_{j in common} w_j w_j^T certifies rank dim - 2 when its third-smallest
    eigenvalue is clearly positive; the other pairs go to :func:`_rank_by_svd`.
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
        keep[idx] = _rank_by_svd(common[idx], words, work, dim)
    return keep


def _rank_by_svd(common: np.ndarray, words: np.ndarray, work: np.ndarray, dim: int
                 ) -> np.ndarray:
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
            adjacent[unclear] = _no_third_ray_contains(common[start + unclear], words, dim - 2)
        result[start : start + block.shape[0]] = adjacent
    return result
