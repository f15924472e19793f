# pre-commit hooks (https://pre-commit.com): `pip install pre-commit && pre-commit install`.
# Every hook is a local one using the tools of the active environment (.venv with the test
# extra, and the Rust toolchain), so nothing is downloaded at commit time.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: python -m ruff check
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: python -m ruff format --check
        language: system
        types: [python]
      - id: rustfmt
        name: cargo fmt
        entry: cargo fmt --all --check
        language: system
        types: [rust]
        pass_filenames: false
      - id: clippy
        name: cargo clippy
        entry: cargo clippy --workspace --all-targets --quiet -- -D warnings
        language: system
        types: [rust]
        pass_filenames: false
      - id: mypy
        name: mypy (the package)
        entry: python -m mypy python/armillary
        language: system
        types: [python]
        pass_filenames: false
