midas_add_library(plan SOURCES plan.cpp plan_io.cpp DEPS midas::common PRIVATE_DEPS nlohmann_json::nlohmann_json)
