# .csg dump conformance corpus (README.md): one golden ctest per corpus file, a live test that
# regenerates every expected file with the openscad on PATH, and a self-test of the comparison.
scadform_corpus_tests(dump)
