# The repository's own CI on a public host: the same steps as .ci/run, on
# Debian 12 (the Makefile installs every Debian package it needs).
name: ci
on:
  push:
  pull_request:
jobs:
  ci:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    env:
      WERROR: "ON"
    steps:
      - name: tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates make
      - uses: actions/checkout@v4
      - name: mark the checkout safe for git
        run: git config --global --add safe.directory "$GITHUB_WORKSPACE"
      - name: format
        run: make format-check
      - name: build and test (the README's test command)
        run: make test
      - name: clang-tidy
        run: make tidy
      - name: ASan + UBSan
        run: make test-asan
      - name: ThreadSanitizer
        run: make test-tsan
      - name: libFuzzer through .clusterfuzzlite/build.sh
        run: make fuzz-check FUZZ_SECONDS=12
      - name: AFL++ through .clusterfuzzlite/build.sh
        run: make fuzz-check-afl FUZZ_SECONDS=6
