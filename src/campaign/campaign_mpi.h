// A campaign over MPI ranks (Open MPI; built when TRAINBRIDGE_MPI is on).
// The first rank loads the bridges and sends their modal texts to the
// others; it hands out the cases one at a time to whichever rank asks
// (cases differ in cost with the train's length and the speed), stores
// each record as it arrives and writes the outputs. Every rank runs cases,
// the first on threads beside its dispatching. Records travel as text and
// are read back from it, so the outputs are a one-thread run's, bit for bit.
#pragma once

#include "campaign/campaign_runner.h"

#include <string>
#include <vector>

namespace tb {

// Whether this process was started by an MPI launcher (mpirun, srun): its
// environment says so. Outside one, a campaign runs on threads alone.
bool isStartedByMpi();

// MPI_Init_thread for the life of the object (only its thread calls MPI).
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int getRank() const { return rank_; }
    int getSize() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

// The first rank's status, and the largest over the ranks, on every rank.
int broadcastStatus(int status);
int agreeOnStatus(int status);
// The first rank's texts on every rank.
std::vector<std::string> broadcastTexts(const std::vector<std::string>& texts);

// The first rank: every record in case order (the store is used there
// alone); the other ranks: none, once no case is left.
std::vector<nlohmann::json> runCampaignOnRanks(const MpiSession& mpi, const CampaignPlan& plan, const CaseStore* store,
                                               int threads, const ProgressCallback& progress);

}  // namespace tb
