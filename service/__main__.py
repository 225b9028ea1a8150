"""``python -m service``: serve the API (settings from ``ATTITUDE_*``)."""

from service.server import serve

if __name__ == "__main__":
    serve()
