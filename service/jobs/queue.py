"""The queued jobs of one process, taken round-robin across owners: one key's queue
never holds back another's job."""

from __future__ import annotations

import collections

__all__ = ["FairQueue"]


class FairQueue:
    """Queued jobs, taken round-robin across owners: the oldest job of the owner
    served least recently (an owner never served first). The owners are the
    configured keys, so their turns are few to remember. Not locked: used under the
    manager's condition."""

    def __init__(self) -> None:
        self._queues: dict[str, collections.deque[tuple[int, str]]] = {}
        self._served: dict[str, int] = {}
        self._count = 0            # a sequence: arrival of jobs and turns of owners

    def append(self, job_id: str, owner: str) -> None:
        self._count += 1
        self._queues.setdefault(owner, collections.deque()).append((self._count, job_id))

    def popleft(self) -> tuple[str, str]:
        """The next job and its owner (IndexError when none is queued)."""
        if not self._queues:
            raise IndexError("no job queued")
        owner = min(self._queues,
                    key=lambda name: (self._served.get(name, 0), self._queues[name][0][0]))
        queue = self._queues[owner]
        _, job_id = queue.popleft()
        self._count += 1
        self._served[owner] = self._count
        if not queue:
            del self._queues[owner]
        return job_id, owner

    def __len__(self) -> int:
        return sum(len(queue) for queue in self._queues.values())
