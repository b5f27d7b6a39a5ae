// The Catalyst adaptor of the in situ mini-simulation (psl_insitu_sim.cxx): hands each rank's
// piece of the grid (a vtkImageData with its extent inside the whole extent, point arrays
// "velocity" (3 components) and "temperature") to the legacy Catalyst API (vtkCPProcessor with a
// v2-format Python script, vtkCPPythonScriptV2Pipeline) once per step, with the time and step.
//
// The arrays are passed without copies: the solver's own storage (the owned planes and the upper
// halo plane, which the neighbouring pieces share) backs them.
#ifndef psl_insitu_adaptor_h
#define psl_insitu_adaptor_h

#include <mpi.h>

#include <string>

// One rank's piece as the solver holds it, in Catalyst's terms.
struct PslInSituPiece
{
  int WholeExtent[6]; // point index ranges of the whole grid
  int Extent[6];      // this rank's points (empty: Extent[1] < Extent[0])
  double Origin[3];
  double Spacing[3];
  double* Temperature; // point values over Extent (x fastest), or nullptr
  double* Velocity;    // 3 values a point over Extent, or nullptr (a step without vectors)
};

class PslInSituAdaptor
{
public:
  PslInSituAdaptor() = default;
  ~PslInSituAdaptor();
  PslInSituAdaptor(const PslInSituAdaptor&) = delete;
  PslInSituAdaptor& operator=(const PslInSituAdaptor&) = delete;

  // Starts Catalyst on `comm` with the v2 script `script`; false (and a message on stderr) when
  // the script cannot be loaded: the simulation then runs on without in situ output.
  // `skipXDisplayTest`: ParaView's --disable-xdisplay-test. Under one Xvfb, a rank whose X
  // display test loses the connection race turns remote rendering off for itself alone, and the
  // first render's data delivery then deadlocks (docs/reliability.md); without the test every
  // rank reports the same, and a lost connection fails where the render window opens.
  bool Initialize(MPI_Comm comm, const std::string& script, bool skipXDisplayTest = false);
  // Hands the piece to Catalyst for step `step` at `time`; false when Catalyst reported a
  // failure (the caller goes on). Every rank must call it, with an empty piece if need be.
  bool CoProcess(const PslInSituPiece& piece, double time, int step);
  void Finalize();

private:
  struct Internals;
  Internals* State = nullptr;
};

#endif
