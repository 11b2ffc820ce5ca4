# The vocal tract at the CLI (flows/wra_tract, flows/prescribed_flow, plugins/postprocessors/sound):
# check_tract.py runs inputs/decks/tract_pulse.toml and a short inputs/decks/m5_swelling_tract.toml
# (sound.wav readable with its rate and duration by `sox --i`;
# the implicit p_sup = the tract's p_g at every level; a bitwise restart through the tract; the
# refusal of an impossible section count; an area table relative to the deck). About 40 s.
add_test(NAME tract_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tract.py $<TARGET_FILE:vfsim>
          ${PROJECT_SOURCE_DIR}/inputs/decks ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(tract_cli PROPERTIES LABELS "coupling;tract" TIMEOUT 600)
