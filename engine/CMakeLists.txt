# snake_engine: the Bullet train. Public headers in engine/, the Bullet builders and the
# recorder in engine/detail/ (included only by engine/ and its tests; tests/layout_check).
add_library(snake_engine
  robot_spec.cpp
  parameters.cpp
  run_record.cpp
  simulation.cpp
  stage_profile.cpp
  detail/bullet_world.cpp
  detail/train_builder.cpp
  detail/arena_builder.cpp
  detail/recorder.cpp
  detail/contact_model.cpp
  detail/canonical_order.cpp
  detail/contact_cache.cpp
)
add_library(snakesweep::engine ALIAS snake_engine)
# Bullet only behind engine/detail/: no public header includes it
target_link_libraries(snake_engine PUBLIC snake_base PRIVATE PkgConfig::BULLET Eigen3::Eigen $<BUILD_INTERFACE:snake_warnings>)

add_subdirectory(wheel)
