# GitHub Classroom: grades a student's push with the public tests, headless (Mesa llvmpipe, no GPU), in GitHub's
# runners. Copy into the template repository (the one `texgl package-student` writes) as
# .github/workflows/texgl-classroom.yml and set ASSIGNMENT. The grade is the same per-submission unit as
# `texgl grade` and `texgl grade-batch`: results.json (Gradescope's format) and report.html are kept as artifacts.
name: texgl autograding
on:
  push:
  workflow_dispatch:
permissions:
  contents: read
env:
  ASSIGNMENT: 01_mapping
jobs:
  grade:
    runs-on: ubuntu-22.04
    timeout-minutes: 15
    steps:
      - name: Check out the submission
        uses: actions/checkout@v4
      - name: Install texgl (Debian packages and .venv, as make test does)
        run: make setup && echo "$PWD/.venv/bin" >> "$GITHUB_PATH"
      - name: Grade with the public tests
        run: texgl grade "$ASSIGNMENT" --results results.json --report report.html
      - name: Keep the results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: texgl-results
          path: |
            results.json
            report.html
