"""A job's points cut into chunks, computed and written out one by one."""

from __future__ import annotations

__all__ = ["chunk_ranges", "chunk_count"]


def chunk_count(total: int, size: int) -> int:
    """How many chunks of at most ``size`` points hold ``total`` points (at least one)."""
    if size < 1:
        raise ValueError("a chunk holds at least one point")
    return max(1, -(-total // size))


def chunk_ranges(total: int, size: int) -> list[tuple[int, int]]:
    """``[start, stop)`` of each chunk of ``total`` points, in order, each of ``size``
    points but the last; one empty chunk for ``total == 0``."""
    count = chunk_count(total, size)
    return [(i * size, min(total, (i + 1) * size)) for i in range(count)]
