# The same as .ci/run: the README's test command, on Debian 12 (the platform the scripts install
# for). A second job builds the course page and publishes it to GitHub Pages from main.
name: ci
on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git ca-certificates nodejs npm
      - uses: actions/checkout@v4
      - run: scripts/test

  page:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - run: apt-get update -qq && apt-get install -y -qq git ca-certificates
      - uses: actions/checkout@v4
      - run: scripts/setup && cmake --preset web && cmake --build --preset web
      - uses: actions/upload-pages-artifact@v3
        with:
          path: build/web/site

  publish:
    if: github.ref == 'refs/heads/main'
    needs: [test, page]
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
