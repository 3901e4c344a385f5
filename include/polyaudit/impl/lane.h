#pragma once
// The implementations under test are templates compiled twice: once with
// -ffp-contract=off (float and double lanes) and once with -ffp-contract=fast
// -mfma (the FMA lane). Each compilation puts them in its own namespace, named
// by POLYAUDIT_FP_LANE, so the two sets of instantiations never merge at link.
#ifndef POLYAUDIT_FP_LANE
#define POLYAUDIT_FP_LANE strict_fp
#endif
