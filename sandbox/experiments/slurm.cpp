#include "sandbox/experiments/slurm.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace carry::sandbox {

std::string task_time_limit(const Sweep& sweep, const SlurmJob& job) {
  const double runs = std::ceil(static_cast<double>(sweep.points.size()) / job.tasks);
  const long s = static_cast<long>(std::ceil(2.0 * runs * job.seconds_per_run + 300.0));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

std::string slurm_script(const Sweep& sweep, const SlurmJob& job) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# carry sweep " << sweep.def.file << ": " << sweep.points.size() << " runs in " << job.tasks
    << " array tasks, about " << job.seconds_per_run << " s each (measured).\n"
    << "# Submit with: sbatch " << job.out_dir << "/sweep.sbatch\n"
    << "# Then merge: " << job.carry_path << " sweep --aggregate " << job.out_dir << "\n"
    << "# Rerun task I alone (a cancelled or failed task; its complete runs are kept): sbatch --array=I "
    << job.out_dir << "/sweep.sbatch\n"
    << "#SBATCH --job-name=carry-sweep\n"
    << "#SBATCH --array=1-" << job.tasks << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --time=" << task_time_limit(sweep, job) << "\n"
    << "#SBATCH --output=" << job.out_dir << "/slurm/task_%a.txt\n"
    << "set -euo pipefail\n"
    << "'" << job.carry_path << "' sweep '" << sweep.def.file << "' --out '" << job.out_dir
    << "' -j 1 --shard \"${SLURM_ARRAY_TASK_ID}/" << job.tasks << "\"\n";
  return s.str();
}

}  // namespace carry::sandbox
