"""No launch button that points nowhere: Colab and Binder only once the repository is set.

sphinx-book-theme draws a launch button for every service in ``launch_buttons`` whenever a
``repository.url`` is given, placeholder or not, and fails on an empty one. This Sphinx
extension (listed in ``_config.yml``) removes the services before any page is written when
``repository.url`` is unset, so the pages show no Colab or Binder button; with a URL they
open that repository's notebook, whose setup cell (:mod:`bookkit.setup_cell`) installs the
package. The theme has no switch for this, hence the few lines here.

Examples
--------
>>> options = {"repository_url": "", "launch_buttons": {"colab_url": "https://colab"}}
>>> without_unset_launchers(options)["launch_buttons"]
{}
>>> options["repository_url"] = "https://github.com/a/b"
>>> without_unset_launchers(options)["launch_buttons"]
{'colab_url': 'https://colab'}
"""

from __future__ import annotations

from typing import Any

__all__ = ["LAUNCHERS", "setup", "without_unset_launchers"]

#: The keys of ``launch_buttons`` that draw a button opening the repository's notebook.
LAUNCHERS = ("binderhub_url", "jupyterhub_url", "colab_url", "deepnote_url", "jupyterlite_url",
             "thebe")


def without_unset_launchers(options: dict[str, Any]) -> dict[str, Any]:
    """The theme options without launch services when ``repository_url`` is unset."""
    if str(options.get("repository_url") or "").strip():
        return options
    launch = {k: v for k, v in (options.get("launch_buttons") or {}).items()
              if k not in LAUNCHERS}
    return {**options, "launch_buttons": launch}


def _config_inited(app: Any, config: Any) -> None:
    config.html_theme_options = without_unset_launchers(dict(config.html_theme_options or {}))


def setup(app: Any) -> dict[str, Any]:
    """Sphinx entry point: drop the launch services at ``config-inited`` if need be."""
    app.connect("config-inited", _config_inited)
    return {"version": "0.1", "parallel_read_safe": True, "parallel_write_safe": True}
