"""The statistics of the paper's tables, each a small pure function with
hand-worked tests (tests/experiments/test_paper_statistics.py).

Percentiles are nearest-rank (the exact rank ceil(q n); `parkstack bench`
computes it in floating point, which for some n is one rank higher). A run that
found no path within its budget is censored: its time is at least the budget.
Percentiles of times are taken over all runs with the censored ones at the
budget; where the nearest rank falls on a censored run, the percentile is only
a lower bound (shown as "> 10 s"). For the 95th percentile that is exactly
when more than 5 % of the runs timed out.
"""
import math


def pct(values, q):
    """The nearest-rank q-quantile (0 < q <= 1) of values; None if empty."""
    v = sorted(values)
    return v[rank(q, len(v)) - 1] if v else None


def rank(q, n):
    """The 1-based nearest rank of the q-quantile of n values."""
    return max(1, math.ceil(q * n - 1e-9))


def censored_pct(found_values, runs, budget, q):
    """The q-quantile over `runs` runs of which those in found_values found a
    path and the rest are censored at `budget`: (value, censored). None, False
    when there are no runs."""
    if runs == 0:
        return None, False
    k = rank(q, runs)
    if k > len(found_values):
        return budget, True
    return sorted(found_values)[k - 1], False


def wilson(successes, trials, z=1.959963984540054):
    """Wilson's score interval for a proportion (95 % by default): (low, high)."""
    if trials == 0:
        return None, None
    p = successes / trials
    denominator = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    # At 0 or all successes the bound is 0 or 1 exactly (centre - half cancels to rounding error).
    return (0.0 if successes == 0 else centre - half), (1.0 if successes == trials else centre + half)


def binomial_at_least(k, n, p):
    """P(X >= k) for X ~ Binomial(n, p), summed in log space (exact to rounding)."""
    if k <= 0:
        return 1.0
    if p >= 1.0:
        return 1.0
    if p <= 0.0:
        return 0.0
    log_p, log_q = math.log(p), math.log1p(-p)
    log_c = math.lgamma(n + 1)
    return min(1.0, sum(math.exp(log_c - math.lgamma(i + 1) - math.lgamma(n - i + 1) + i * log_p + (n - i) * log_q)
                        for i in range(k, n + 1)))


def bootstrap_quantile_ci(values, q, level=0.95):
    """The percentile bootstrap interval of the nearest-rank q-quantile, computed
    exactly instead of by resampling: the resampled quantile is at most the j-th
    smallest value x_(j) when at least rank(q, n) of the n draws are, which is
    Binomial(n, j / n) >= rank. Deterministic, and the limit of resampling with
    ever more resamples (tests/experiments/test_paper_statistics.py holds it to a
    seeded resampling of 20,000)."""
    v = sorted(values)
    n = len(v)
    if n == 0:
        return None, None
    k = rank(q, n)

    def smallest_j(alpha):  # the least j with P(resampled quantile <= x_(j)) >= alpha
        lo, hi = 1, n
        while lo < hi:
            mid = (lo + hi) // 2
            if binomial_at_least(k, n, mid / n) >= alpha:
                hi = mid
            else:
                lo = mid + 1
        return lo

    tail = (1 - level) / 2
    return v[smallest_j(tail) - 1], v[smallest_j(1 - tail) - 1]


def median(values):
    """The nearest-rank median (the lower middle for an even count)."""
    return pct(values, 0.5)
