find_package(GTest REQUIRED)

ft_add_subdirectories(core scenes sim render metrics dataset model generator viewer preview
                      benchmarks reports tools install cmake slurm fuzz)
