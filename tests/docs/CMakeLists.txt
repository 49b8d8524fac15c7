# The docs check (scripts/check_docs.sh, issue 16): links, anchors, images, commit hashes,
# program names and repository paths in README.md and docs/ resolve; no absolute machine paths.
# Text only: it builds nothing and runs in well under a second.
add_test(NAME docs_check COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_docs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES LABELS docs)
