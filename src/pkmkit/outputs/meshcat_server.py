"""The meshcat server of pkmkit's viewer, bound to one address.

meshcat's own server listens on every interface; this one serves the same scene on
``--host`` only (127.0.0.1 unless told otherwise). Run as
``python -m pkmkit.outputs.meshcat_server --host 127.0.0.1``; it prints the ``zmq_url=``
and ``web_url=`` lines that :class:`~pkmkit.outputs.viewer.MachineViewer` reads.
"""

from __future__ import annotations

import argparse
import contextlib

from meshcat.servers.zmqserver import ZMQWebSocketBridge

__all__ = ["main"]


class _Bridge(ZMQWebSocketBridge):
    """meshcat's bridge with its web server bound to ``self.host``."""

    def make_app(self):
        app = super().make_app()
        listen = app.listen

        def bound(port, **options):
            return listen(port, address=self.host, **options)

        app.listen = bound
        return app


def main() -> None:
    """Serve Meshcat on ``--host`` until stopped."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    args = parser.parse_args()
    bridge = _Bridge(host=args.host)
    print(f"zmq_url={bridge.zmq_url}", flush=True)
    print(f"web_url={bridge.web_url}", flush=True)
    with contextlib.suppress(KeyboardInterrupt):  # stopped by the viewer
        bridge.run()


if __name__ == "__main__":
    main()
