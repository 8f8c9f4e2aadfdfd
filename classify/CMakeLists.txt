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
add_library(snakesweep::classify ALIAS snake_classify)
# FFTW and Eigen only inside: no public header includes them
target_link_libraries(snake_classify PUBLIC snake_base PRIVATE PkgConfig::FFTW3 Eigen3::Eigen $<BUILD_INTERFACE:snake_warnings>)
