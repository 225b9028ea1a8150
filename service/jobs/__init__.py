"""Long studies as jobs: records in SQL, results as Parquet, chunks run by an executor.

- :mod:`.chunks`: a job's points cut into chunks (pure);
- :mod:`.processes`: the registry of what a job may run (``sweeps``, ``columns``,
  ``design``, ``samples``, ``sensitivity``): each process is the functions of the
  evaluation layer (:mod:`service.evaluate`) that its synchronous route itself uses;
- :mod:`.records`: the job records (SQLAlchemy 2: SQLite by default, PostgreSQL);
- :mod:`.table`: the job table, its records read out and the statuses of a job;
- :mod:`.store_faults`: a job store that cannot be read or written, its SQLite file
  watched and read read-only when it cannot be written;
- :mod:`.quotas`: what one owner may have active and stored;
- :mod:`.results`: the Parquet file of a job's results (pyarrow on fsspec) and every
  other format streamed from it;
- :mod:`.executors`: where chunks run: threads of the service's own process, or a
  Dask distributed cluster;
- :mod:`.manager`: a job's life: queued, run chunk by chunk, watched, stopped,
  resumed after its process died;
- :mod:`.queue`: the queued jobs, taken round-robin across owners;
- :mod:`.problems`: the problem+json a failed job carries;
- :mod:`.cleanup`: the start-up clean-up of both stores and the sweep of expired jobs.

Nothing here knows HTTP: :mod:`service.api.jobs` is the routes.
"""
