"""`texgl grade-batch`: a class of submissions graded by the one-submission grader (autograder.grade), in
parallel workers, resumably, with a class report. One module per job: discover (what the submissions are),
store (atomic per-student records, digests, resume), run (the executors), report (CSV/JSON/HTML),
similarity (the plagiarism signal)."""
