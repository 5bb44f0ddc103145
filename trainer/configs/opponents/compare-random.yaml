# The unseeded twin of compare-seeded.yaml: random first populations, everything else the same.
base: compare-seeded.yaml
name: compare-random
