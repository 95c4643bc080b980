# Build the book with the README's two commands on every push to main, and publish
# book/_build/html to GitHub Pages (the Jupyter Book documentation's recipe: upload the
# HTML as a Pages artifact, then deploy it).
name: book

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - uses: actions/setup-node@v4
        with:
          node-version: "20"
      - name: Test
        run: make test
        env:
          # the browser tests drive the runner's preinstalled Chrome (never a downloaded one)
          SOFTGRASP_CHROMIUM: /usr/bin/google-chrome
      - name: Build the book
        run: make book
      - uses: actions/configure-pages@v5
      - uses: actions/upload-pages-artifact@v3
        with:
          path: book/_build/html

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
