"""What one owner may have stored and running: the quotas a submission is checked
against, in the transaction that adds it (:meth:`~.records.Store.add_within`)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Quotas", "QuotaExceeded", "QUOTA_RETRY_SECONDS", "check"]

#: Seconds a client over its quota of active jobs is told to wait (``Retry-After``).
QUOTA_RETRY_SECONDS = 10


@dataclass(frozen=True)
class Quotas:
    """The most one owner may have: active jobs, stored jobs (every job not dismissed)
    and bytes of results stored."""

    active: int
    stored: int
    bytes: int


class QuotaExceeded(Exception):
    """A submission over one of its owner's :class:`Quotas`: ``setting`` names it,
    ``detail`` says it with the numbers, ``retry_after`` is the seconds to wait when
    waiting helps (None when only deleting jobs does)."""

    def __init__(self, setting: str, detail: str, retry_after: int | None) -> None:
        super().__init__(detail)
        self.setting = setting
        self.detail = detail
        self.retry_after = retry_after


def check(quotas: Quotas, active: int, stored: int, used: int) -> None:
    """:class:`QuotaExceeded` for the first of ``quotas`` an owner with these jobs is at."""
    if active >= quotas.active:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_ACTIVE",
                            f"{active} active jobs, the most a key may have "
                            f"(ATTITUDE_JOB_MAX_ACTIVE): submit again once one has ended or "
                            f"been dismissed", QUOTA_RETRY_SECONDS)
    if stored >= quotas.stored:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_STORED",
                            f"{stored} stored jobs, the most a key may have "
                            f"(ATTITUDE_JOB_MAX_STORED): dismiss (DELETE) jobs to make room",
                            None)
    if used >= quotas.bytes:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_BYTES",
                            f"{used} bytes of results stored, at or over the {quotas.bytes} "
                            f"a key may have (ATTITUDE_JOB_MAX_BYTES): dismiss (DELETE) jobs "
                            f"to make room", None)
