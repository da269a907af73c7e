// Report figures of flange's files, one function per figure (flange plot
// ...; PNG, SVG or PDF by the output's extension, docs/commands/plot.md).
// Each reads its input, draws, writes the figure atomically and returns the
// line the command prints; bad input throws InputError (or
// std::invalid_argument for a malformed request).
#pragma once
#include <limits>
#include <string>
#include <vector>

namespace flange::renders {

struct FigureJob {
  std::string file;                   // input (results, track, irregularities, pair HDF5)
  std::string out;                    // figure file
  std::string title;                  // empty: the input's name
  int width = 1200, height = 800;     // pixels (PNG) or points (SVG, PDF)
  std::string vs = "time";            // abscissa of time histories: time or distance
  std::vector<std::string> vars;      // ResultsFigure: dataset names
  std::vector<std::string> profiles;  // ProfilesFigure: files or standard names
  int wheelset = 1;                   // DerailmentFigure, GangwayFigure: from the front, from 1
  double time = 0.0;                  // ContactFigure, PatchFigure: s
  std::string wheel = "1L";           // ContactFigure, PatchFigure: wheelset number and side
  std::string table;                  // ContactFigure: the run's contact table (empty: the one the results name)
  std::string slot;                   // PatchFigure: tread or flange (empty: the one carrying more load)
  double at = std::numeric_limits<double>::quiet_NaN();  // CreepFigure: swept value of the patch drawn (NaN: middle)
  std::string x;                   // ScanFigure: the parameter along x (empty: the first numeric one)
  std::vector<std::string> where;  // ScanFigure: KEY=VALUE, only the cases with these values
  std::string ramp_track;          // ResultsFigure against distance: a track file whose cant ramps' ends are marked
};

// Where the cant of either rail of a track changes its slope (the ends of
// its ramps, m along the track): the middle of each stretch over which the
// slope changes, where the change is at least half the steepest slope (a
// smoothed end is marked at its arc's middle, as an unsmoothed one at its
// kink).
std::vector<double> CantRampEnds(const std::vector<double>& s, const std::vector<double>& cant_left,
                                 const std::vector<double>& cant_right);

// results files
std::string ResultsFigure(const FigureJob& j);     // time histories, one panel per unit
std::string DerailmentFigure(const FigureJob& j);  // derailment quotients with their limits (§1.4.3.1.4)
std::string GangwayFigure(const FigureJob& j);     // a wheelset in its flangeway (Figure 1.245)
std::string ContactFigure(const FigureJob& j);     // a wheel on its rail with the contact forces
std::string PatchFigure(const FigureJob& j);       // a contact patch's adhesion and slip (FASTSIM)
// track and irregularity files
std::string TrackFigure(const FigureJob& j);           // plan, curvature and cant
std::string IrregularitiesFigure(const FigureJob& j);  // both rails and their PSD against the target
// assessment
std::string ComfortFigure(const FigureJob& j);  // Cc(t) with the classes, P_DE(t), P_CT's means (flange comfort -o)
// stability
std::string ModesFigure(const FigureJob& j);  // root locus, damping and frequency against speed (flange modes -o)
std::string CriticalSpeedFigure(const FigureJob& j);  // bifurcation diagram (flange critical-speed -o)
// scans (flange scan): vars are the quantities, one panel each; one line per
// combination of the other parameters' values, the cases that did not
// complete marked; file: summary.h5 or the scan's folder
std::string ScanFigure(const FigureJob& j);
// contact mechanics
std::string CreepFigure(const FigureJob& j);  // creep curves of a sweep (flange creep -o) and one patch
// profiles
std::string PairFigure(const FigureJob& j);      // a profile pair (flange pair -o): dr, angles, E(y), conicity
std::string ProfilesFigure(const FigureJob& j);  // profiles to scale with their curvature

}  // namespace flange::renders
