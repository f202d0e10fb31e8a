"""`stancelab web`: interactive stance planning in the browser (a Viser server).

:func:`start_app` / :func:`run_app` start the server on 127.0.0.1; each browser tab gets its own
:class:`~web.session.Session`. Edits are pure (:func:`apply_edit`), so the rules are tested
without a browser.
"""

from web.app import WebApp, run_app, start_app
from web.edits import EditRejected, apply_edit
from web.settings import ServerSettings

__all__ = ["EditRejected", "ServerSettings", "WebApp", "apply_edit", "run_app", "start_app"]
