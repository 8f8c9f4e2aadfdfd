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

# The isolated-wheel theory: no Bullet, Eigen + Boost.Odeint (header-only).
add_library(snake_wheel
  wheel_model.cpp
  wheel_flow.cpp
  wheel_fixpoints.cpp
  wheel_bifurcations.cpp
  wheel_cycles.cpp
)
target_include_directories(snake_wheel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snake_wheel PUBLIC Eigen3::Eigen Boost::headers)
