# Stancelab: `make demo` sets up and runs the main job; `make test` sets up and runs every test.
PYTHON ?= python3.11
VENV := .venv
UV := $(shell command -v uv 2>/dev/null || echo $(HOME)/.local/bin/uv)
export UV_PROJECT_ENVIRONMENT := $(VENV)

.PHONY: setup test demo lint bench docs clean

$(VENV)/.synced: pyproject.toml uv.lock
	@command -v uv >/dev/null 2>&1 || [ -x "$(UV)" ] || $(PYTHON) -m pip install --user --quiet uv
	$(UV) sync --frozen --inexact --python $(PYTHON)
	@touch $@

setup: $(VENV)/.synced

# `make test` also installs the optional robot extra talos (example-robot-data, ~130 MB) so that
# its tests run; `make setup` and `make demo` do not. No stamp: `make bench` syncs exactly and
# would remove it, and a satisfied sync takes 0.3 s.
test: setup
	$(UV) sync --frozen --inexact --python $(PYTHON) --extra talos
	@if [ ! -x /usr/bin/chromium ] && command -v apt-get >/dev/null 2>&1; then \
		sudo=$$([ "$$(id -u)" -eq 0 ] || echo sudo); \
		$$sudo apt-get update && $$sudo apt-get install -y chromium; \
	fi
	$(VENV)/bin/ruff check feasibility scenes balance cli web tests bench
	$(VENV)/bin/mypy
	$(VENV)/bin/python -m pytest -q -p no:cacheprovider

demo: setup
	$(VENV)/bin/python -m cli.demo --report report

lint: setup
	$(VENV)/bin/ruff check feasibility scenes balance cli web tests bench

bench: setup
	@if command -v dpkg >/dev/null 2>&1 && ! dpkg -s libcdd-dev libgmp-dev >/dev/null 2>&1; then \
		sudo=$$([ "$$(id -u)" -eq 0 ] || echo sudo); \
		$$sudo apt-get update && $$sudo apt-get install -y libcdd-dev libgmp-dev; \
	fi
	$(UV) sync --frozen --python $(PYTHON) --group bench
	$(VENV)/bin/python bench/run_all.py

# API reference pages from the docstrings (pdoc, offline): docs/api/index.html.
docs: setup
	$(VENV)/bin/python docs/build_api.py docs/api

clean:
	rm -rf $(VENV)
