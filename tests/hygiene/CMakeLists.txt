# The tree reads as a manual and a reference: no development history in the README, the docs,
# the sources, the configs, the scripts, the tests or the ROS files; the README stays short.
add_test(NAME tree_hygiene COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-hygiene.sh ${PROJECT_SOURCE_DIR})
