# Classification of time series: no Bullet, no robot; FFTW, nanoflann, Eigen.
add_library(snake_classify
  fft.cpp
  spectrum.cpp
  spectral_lines.cpp
  embedding.cpp
  jacobians.cpp
  lyapunov.cpp
  noise.cpp
  multivariate.cpp
  global_model.cpp
  zero_one.cpp
  ranks.cpp
  surrogates.cpp
  classify.cpp
  label_stages.cpp
  stationarity.cpp
  robot_labels.cpp
  benettin.cpp
  cross_distance.cpp
  reference_flows.cpp
  published_flows.cpp
  evidence_report.cpp
  label.cpp
)
target_include_directories(snake_classify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snake_classify PUBLIC snake_base PkgConfig::FFTW3 PRIVATE Eigen3::Eigen)
