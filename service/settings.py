"""Service settings, read from the environment with the prefix ``ATTITUDE_``."""

from __future__ import annotations

from pydantic import Field, SecretStr
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["Settings"]


class Settings(BaseSettings):
    """Every knob of the service; e.g. ``ATTITUDE_PORT=9000``."""

    model_config = SettingsConfigDict(env_prefix="ATTITUDE_", extra="ignore")

    host: str = Field("127.0.0.1", description="Interface to listen on")
    port: int = Field(8000, ge=1, le=65535, description="TCP port")
    workers: int = Field(1, ge=1, description="Number of worker processes (under gunicorn)")
    log_level: str = Field("info", description="Log level: debug, info, warning, error")
    max_body_bytes: int = Field(8 * 1024 * 1024, ge=0, description="Largest request body [B]")
    batch_max_items: int = Field(10_000, ge=1, description="Most items in one batch request")
    sweep_max_points: int = Field(1_000_000, ge=1, description="Largest sweep grid")
    samples_max_points: int = Field(1_000_000, ge=1, description="Most points of one sample")
    sensitivity_max_evaluations: int = Field(
        1_000_000, ge=1, description="Most design points one sensitivity request evaluates, "
                                     "N (D + 2)")
    response_max_samples: int = Field(
        100_000, ge=2, description="Most time samples in one time response")
    design_max_evaluations: int = Field(
        20_000, ge=10, description="Most steady states one design request evaluates")
    design_max_seconds: float = Field(
        10.0, gt=0, description="Wall time after which a design stops searching [s]")
    cors_origins: list[str] = Field(
        default_factory=list, description="Origins allowed by CORS; empty: CORS off")
    api_key: SecretStr | None = Field(
        None, description="When set, /v1/* requires 'Authorization: Bearer <key>'")
    api_keys: list[SecretStr] = Field(
        default_factory=list, description="More keys, a JSON list, beside api_key: any of "
                                          "them opens /v1/*; each sees only its own jobs")
    access_log: bool = Field(True, description="One JSON log line per request")
    opentelemetry: bool = Field(
        False, description="FastAPI's OpenTelemetry instrumentation (traces, metrics, logs "
                           "to the providers an OpenTelemetry SDK configures); off, a "
                           "request does not ask whether a provider is configured")
    keep_alive_seconds: int = Field(
        75, ge=1, description="HTTP keep-alive timeout, above common proxy idle timeouts [s]")
    drain_seconds: float = Field(
        5.0, ge=0, description="After SIGTERM: how long /readyz answers 503 while requests "
                               "are still served, before shutdown starts [s]")
    graceful_shutdown_seconds: int = Field(
        20, ge=1, description="How long in-flight requests may run once shutdown starts [s]")
    max_requests: int = Field(
        0, ge=0, description="Restart a worker after this many requests; 0: never")
    max_requests_jitter: int = Field(
        0, ge=0, description="Up to this many requests more, drawn per worker, so that "
                             "workers do not restart together")
    worker_timeout_seconds: int = Field(
        60, ge=2, description="A worker whose event loop is blocked this long is killed "
                              "and replaced [s]")
    memory_in_flight_mib: int = Field(
        800, ge=1, description="Estimated memory of the heavy requests computed or sent at "
                               "once in one worker; see docs/operations.md, 'Sizing the "
                               "budget' [MiB]")
    admission_wait_seconds: float = Field(
        10.0, ge=0, description="How long a request waits for the memory budget before a "
                                "503 with Retry-After [s]")
    request_deadline_seconds: float = Field(
        20.0, gt=0, description="Wall time a heavy request may compute; past it a 503 that "
                                "says so [s]")
    work_max_evaluations: int = Field(
        5_000_000, ge=1, description="Most evaluations one request's computation counts "
                                     "(integrator right-hand sides and events, points of "
                                     "sweeps, rows, items); past it a 422 that says so")
    write_timeout_seconds: float = Field(
        30.0, gt=0, description="Time a client may take to accept each block of a streamed "
                                "answer before the answer is cut short [s]")
    max_connections: int = Field(
        1000, ge=1, description="Open connections per worker; a request on a connection "
                                "over the cap gets a 503")
    max_head_bytes: int = Field(
        64 * 1024, ge=1024, description="Largest request line and headers; more: 431 [B]")
    head_timeout_seconds: float = Field(
        10.0, gt=0, description="Time allowed for a request line and headers to arrive, "
                                "from the connection's first byte [s]")
    body_timeout_seconds: float = Field(
        30.0, gt=0, description="Time allowed for a request body to arrive, from the end "
                                "of its headers [s]")
    data_dir: str = Field(
        "data", description="Folder of the service's state: the jobs' SQLite database and "
                            "results when no other URL is given")
    database_url: str | None = Field(
        None, description="SQLAlchemy URL of the job records, e.g. "
                          "'postgresql://user:password@host/db' (psycopg 3); default a SQLite "
                          "file in data_dir")
    results_url: str | None = Field(
        None, description="fsspec URL under which job results are written, e.g. "
                          "'s3://bucket/prefix'; default the folder 'results' in data_dir")
    dask_scheduler: str | None = Field(
        None, description="Dask distributed scheduler, e.g. 'tcp://host:8786': job chunks "
                          "run on its workers; default on this process's threads")
    job_max_points: int = Field(
        100_000_000, ge=1, description="Most points (grid points, rows) of one job")
    job_chunk_points: int = Field(
        100_000, ge=1, description="Points computed and written as one chunk of a job")
    job_chunks_in_flight: int = Field(
        2, ge=1, description="Chunks of one job submitted at once (their answers are held "
                             "until written)")
    job_workers: int = Field(
        1, ge=1, description="Threads computing chunks on this process (without Dask)")
    job_runners: int = Field(
        2, ge=1, description="Jobs this process runs at once; more wait, accepted")
    job_retries: int = Field(
        3, ge=0, description="Times Dask runs a chunk again whose worker died")
    job_stale_seconds: float = Field(
        15.0, gt=0, description="A running job whose process has not been heard of for this "
                                "long is taken over by another [s]")
    job_retention_seconds: float = Field(
        7 * 24 * 3600.0, gt=0, description="A finished job (successful, failed, dismissed) "
                                           "and its results are deleted this long after it "
                                           "finished [s]")
    job_max_active: int = Field(
        4, ge=1, description="Most accepted or running jobs per key (without keys: in all); "
                             "more: 429 with Retry-After")
    job_max_stored: int = Field(
        100, ge=1, description="Most stored jobs per key (without keys: in all), every job "
                               "not dismissed; more: 429")
    job_max_bytes: int = Field(
        5 * 1024**3, ge=1, description="Most bytes of results stored per key (without keys: "
                                       "in all); a submission once they are reached: 429 [B]")
    job_event_streams_per_key: int = Field(
        8, ge=1, description="Most event streams of active jobs open at once per key (without "
                             "keys: in all), in each process; more: 429 with Retry-After")
    job_event_streams_per_job: int = Field(
        4, ge=1, description="Most event streams open at once on one job, in each process; "
                             "more: 429 with Retry-After")
    job_event_stream_seconds: float = Field(
        600.0, gt=0, description="An event stream of a job still active this long after it "
                                 "opened ends with a timeout event [s]")
