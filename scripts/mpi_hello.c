/* MPI check of the GPU machine (scripts/gpu_build_and_test.sh, POLYHEDRON_GPU_MPI=on): each rank
   prints its rank and an allreduce, so that an MPI failure shows apart from a LAMMPS one. */
#include <mpi.h>
#include <stdio.h>
int main(int argc, char **argv)
{
  int rank, size;
  double x, sum;
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  x = rank + 1;
  MPI_Allreduce(&x, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  printf("rank %d of %d: allreduce sum %g (expected %g)\n", rank, size, sum, 0.5 * size * (size + 1));
  MPI_Finalize();
  return 0;
}
