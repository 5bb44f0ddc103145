# The unseeded twin of discriminating-seeded.yaml: run without --seed-from, its first populations
# are random; everything else is the same, run seed included.
#   trainer evolve --config trainer/configs/chapter5/discriminating-random.yaml --out runs/random
base: discriminating-seeded.yaml
name: discriminating-random
