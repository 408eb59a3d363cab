# load_client: the load test's HTTP driver (tools/load.sh runs it against a live service).
add_executable(load_client load_client.cpp coefficient_phase.cpp job_phase.cpp
                           slowloris_phase.cpp tally.cpp latency_record.cpp)
target_link_libraries(load_client PRIVATE nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
                      Threads::Threads)
