#pragma once
// The communicator of Shard's collective interfaces is an MPI_Comm. Layers above parallel/ include
// this header for the type and use the primitives of parallel/ (collectives.hpp,
// collective_error.hpp, row_route.hpp, redistribution.hpp, point_halo.hpp, domain.hpp) to
// communicate; only parallel/ (and the MPI-IO of the HDF5 dumps in io/) call MPI.
#include <mpi.h>
