# vsr-dds: command-line DDS tool (print the loopback configuration, publish drive and head
# commands, echo device topics, set parameters). Used by the multi-process tests as the
# commander that gets killed.
vsr_add_executable(vsr-dds SOURCES main.cpp LIBS vsr_app_dds nlohmann_json::nlohmann_json)
