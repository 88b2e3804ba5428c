// plyfrac: the thin main. Everything happens in plyfrac::io::run_application.
#include <plyfrac/io/application.h>

#include <deal.II/base/mpi.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return plyfrac::io::run_application(argc, argv, MPI_COMM_WORLD);
}
