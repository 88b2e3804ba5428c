// plyfrac: the thin main. Everything happens in plyfrac::io::run_application;
// only --version is answered here (the build's version and type are
// compile definitions of this file).
#include <plyfrac/io/application.h>

#include <deal.II/base/config.h>
#include <deal.II/base/mpi.h>

#include <iostream>
#include <string>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc == 2 && std::string(argv[1]) == "--version")
    {
      if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "plyfrac " << PLYFRAC_VERSION << " (" << PLYFRAC_BUILD_TYPE
                  << " build), deal.II " << DEAL_II_PACKAGE_VERSION
                  << std::endl;
      return 0;
    }
  return plyfrac::io::run_application(argc, argv, MPI_COMM_WORLD);
}
