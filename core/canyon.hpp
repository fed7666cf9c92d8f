#pragma once
// Everything a program using canyon as a library needs, in one include.
#include "core/backend/backend.hpp"
#include "core/io/scan_io.hpp"
#include "core/io/sequence.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/odometry/odometry.hpp"
#include "core/odometry/register_scans.hpp"
#include "core/odometry/run_sequence.hpp"
#include "core/version.hpp"
