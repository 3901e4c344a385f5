# A polyaudit fuzz campaign on a GitHub Actions matrix of 4 shards; each
# uploads its log as an artifact, and a merge job writes the bucket report.
# Copy to .github/workflows/ of a project that builds polyaudit.
name: polyaudit fuzz
on:
  schedule:
    - cron: "0 3 * * *"
  workflow_dispatch:
jobs:
  fuzz:
    runs-on: ubuntu-latest
    container: debian:12
    strategy:
      fail-fast: false
      matrix:
        shard: [0, 1, 2, 3]
    env:
      POLYAUDIT_SHARD_INDEX: ${{ matrix.shard }}
      POLYAUDIT_SHARD_COUNT: 4
    steps:
      - uses: actions/checkout@v4
      - name: Build
        run: apt-get update && apt-get install -y make && make build
      - name: Fuzz
        # exit 1 means mismatches were found: the logs are the result
        run: |
          ./build/polyaudit fuzz --shard auto --seed 1 --seconds 1800 \
            --log shard-${{ matrix.shard }}.jsonl --report shard-${{ matrix.shard }}.report.json || [ $? -eq 1 ]
      - uses: actions/upload-artifact@v4
        with:
          name: polyaudit-shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}.*
  merge:
    needs: fuzz
    if: always()
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4
      - name: Build
        run: apt-get update && apt-get install -y make && make build
      - uses: actions/download-artifact@v4
        with:
          pattern: polyaudit-shard-*
          merge-multiple: true
      - name: Merge buckets
        run: ./build/polyaudit merge shard-*.jsonl --out merged.jsonl --summary buckets.json
      - uses: actions/upload-artifact@v4
        with:
          name: polyaudit-buckets
          path: |
            merged.jsonl
            buckets.json
