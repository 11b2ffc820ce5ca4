# `vfsim schema` and `vfsim describe` (label "schema"): the JSON Schema validates every shipped
# deck (python3-jsonschema, TOML read with tomllib) and rejects misspelt keys; describe prints
# every type's parameters with units.
add_test(NAME schema_validates_decks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py $<TARGET_FILE:vfsim> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(schema_validates_decks PROPERTIES LABELS schema TIMEOUT 120)
