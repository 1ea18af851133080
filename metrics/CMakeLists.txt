# ft::metrics: the evaluation metrics of docs/metrics.md, one metric per file. Depends on Eigen
# and core (its parallel loop) only: no sim/, render/, dataset/ or model/
ft_add_library(metrics
  SOURCES
    track_set.cc
    frechet_distance.cc
    fvmd_features.cc
    fvmd.cc
    pairwise_mse.cc
    best_of_k.cc
    mse_min.cc
    mse_mean.cc
    mse_meant.cc
    energy_distance.cc
    kappa.cc
    lrtl.cc
    metric_suite.cc
    metric_columns.cc
    clip_window.cc
    bootstrap.cc
    point_tracks.cc
    occlusion_accuracy.cc
    points_within.cc
    jaccard.cc
    tapvid_metrics.cc
  PUBLIC_LIBS Eigen3::Eigen ft::core
  PRIVATE_LIBS Threads::Threads)
