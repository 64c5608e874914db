# dump polyhedron (src/dump_polyhedron): header and rows (quaternions of polyhedron/set quat/random 11)
deck_test(lammps.dump_polyhedron ARGS
  --expect "^ITEM: ATOMS id type x y z quatw quati quatj quatk shape temperature$"
  --expect "^1 1 0\\.02 0\\.02 0\\.02 0\\.4257901582 -0\\.7282365691 0\\.3344752618 0\\.4201196732 1 300$"
  --expect "^2 2 0\\.06 0\\.06 0\\.06 0\\.05280118606 0\\.6486958871 0\\.1905549685 -0\\.7349112087 2 300$"
  -- -in ${DECKS}/dump_polyhedron.in ${VARS})
