# Language conformance corpus (README.md): one golden ctest per corpus file, a live test that
# regenerates every expected file with the openscad on PATH, and a self-test of its tooling.
scadform_corpus_tests(lang)
