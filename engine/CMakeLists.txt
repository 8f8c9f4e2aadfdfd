add_library(snake_engine
  bullet_world.cpp
  robot_spec.cpp
  parameters.cpp
  train_builder.cpp
  arena_builder.cpp
  simulation.cpp
)
target_include_directories(snake_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snake_engine PUBLIC PkgConfig::BULLET Eigen3::Eigen)
