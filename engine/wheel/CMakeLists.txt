# snake_wheel: the isolated-wheel theory (paper Eq. 3), a second model of the same wheel:
# no Bullet, Eigen + Boost.Odeint (header-only); the force law is engine/force_law.hpp.
add_library(snake_wheel
  model.cpp
  flow.cpp
  fixpoints.cpp
  bifurcations.cpp
  cycles.cpp
  diagram.cpp
  curves.cpp
  report.cpp
)
add_library(snakesweep::wheel ALIAS snake_wheel)
target_link_libraries(snake_wheel PUBLIC snake_base Eigen3::Eigen Boost::headers PRIVATE $<BUILD_INTERFACE:snake_warnings>)
