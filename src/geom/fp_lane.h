#pragma once
// Code with floating-point arithmetic in headers (the implementations under
// test and the double geometry they share) is compiled twice: once with
// -ffp-contract=off (float and double lanes) and once with -ffp-contract=fast
// -mfma (the FMA lane). Each compilation puts its templates in its own inline
// namespace, named by POLYAUDIT_FP_LANE, so that the two sets of
// instantiations never merge at link (nor FMA instructions reach the strict lanes).
#ifndef POLYAUDIT_FP_LANE
#define POLYAUDIT_FP_LANE strict_fp
#endif
