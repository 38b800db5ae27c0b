# config/: YAML files onto Options structs, with errors naming file, line and field.
vsr_add_layer(config
  SOURCES src/yaml.cpp src/fields.cpp src/correlator_yaml.cpp
  DEPENDS vsrover::correlate yaml-cpp)

if(VSR_BUILD_TESTS)
  vsr_add_test(config_test SOURCES test/yaml_test.cpp test/fields_test.cpp LIBS vsrover::config LABELS unit)
endif()
