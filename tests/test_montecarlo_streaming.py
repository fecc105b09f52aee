"""Monte Carlo in bounded memory: chunked sampling, the two-pass streamed statistics, the
order-statistic interval, progress reporting and interruption (slopesim.montecarlo).

The streamed path must give the in-memory path's p95 and maximum bit for bit (exact order
statistics of the same samples) and its mean to rounding.
"""

import tracemalloc

import numpy as np
import pytest
from scipy.stats import binom

from slopesim import ArmModel
from slopesim import montecarlo as mc
from slopesim.montecarlo import (METRICS, STREAM_CHUNK, format_summary, monte_carlo,
                                 order_statistic_interval, p95_convergence, sample_priors)

Q_MID = np.radians([35.0, -50.0, 10.0])
ATTITUDE_ZERO = dict(pitch_sd_deg=0.0, roll_sd_deg=0.0)   # tip and attitude-only metrics all 0


def streamed_priors(arm, n, seed, chunk, draw=mc._draw_priors, **priors):
    """The samples of a streamed run, chunk by chunk as monte_carlo draws them (``draw``: the
    NumPy reference draw or the C one, ``mc._draw_priors_c``)."""
    pr = mc._check_priors(**{**mc.PRIOR_DEFAULTS, "pitch_sd_deg": None, "roll_sd_deg": None,
                             **priors})
    mech_rng, att_rng = mc._prior_streams(seed)
    return [draw(arm, pr, mech_rng, att_rng, min(chunk, n - first), first)
            for first in range(0, n, chunk)]


def binomial_ranks(n, p, c):
    a = (1 - c) / 2
    low, high = int(binom.ppf(a, n, p)), int(binom.ppf(1 - a, n, p)) + 1
    return min(max(low, 1), n), min(max(high, 1), n)


# ---------------------------------------------------------------- sampling in chunks
@pytest.mark.parametrize("draw", [mc._draw_priors, mc._draw_priors_c], ids=["numpy", "c"])
@pytest.mark.parametrize("chunk", [1, 777, 10_000, 20_000, 50_000])
@pytest.mark.parametrize("seed, priors", [
    (5, dict(mass_rel=0.08, payload_sd=0.7, roll_sd_deg=0.4)),
    (123, dict(mass_rel=0.0, com_rel=0.0, payload_sd=0.0, attitude_sd_deg=0.0)),
])
def test_chunked_sampling_equals_one_shot_draw(arm_c, chunk, draw, seed, priors):
    """Chunks of either draw (NumPy or C) concatenate to the one-shot NumPy draw, bit for bit."""
    n = 20_000 if chunk > 1 else 500
    one_shot = sample_priors(arm_c, n, seed=seed, **priors)
    parts = streamed_priors(arm_c, n, seed, chunk, draw, **priors)
    assert len(parts) == -(-n // chunk)
    for key in ("p", "d_pitch", "d_roll"):
        joined = np.concatenate([part[key] for part in parts])
        assert joined.tobytes() == one_shot[key].tobytes(), key


@pytest.mark.parametrize("backend", ["c", "reference"])
def test_prior_validation_applies_to_every_chunk(arm_c, backend):
    """A payload prior reaching zero mass: rejected in the chunk holding the first bad sample."""
    n, chunk, mean, sd = 20_000, 1000, 1.0, 0.3
    z = np.random.default_rng(np.random.SeedSequence(42).spawn(2)[1]).standard_normal((n, 3))
    first_bad = int(np.argmax(mean + sd * z[:, 0] <= 0.0))
    assert first_bad >= chunk                       # not in the first chunk: a later one is checked
    start = first_bad // chunk * chunk
    message = (rf"payload_mean/payload_sd: \d+ of {chunk} sampled payload masses "
               rf"\(samples {start} to {start + chunk - 1} of a streamed run\) are <= 0 kg")
    with pytest.raises(ValueError, match=message):
        monte_carlo(arm_c, Q_MID, n=n, chunk=chunk, payload_mean=mean, payload_sd=sd,
                    backend=backend)
    near_tip = ArmModel(arm_c.params.replace(com=(0.729, 0.476, 0.5)), backend="c")
    with pytest.raises(ValueError, match=r"com_rel: tool CoM distance sampled beyond the link "
                                         r"length \(.*\) \(samples 0 to 99 of a streamed run\)"):
        monte_carlo(near_tip, Q_MID, n=1000, chunk=100, com_rel=0.5, backend=backend)


# ---------------------------------------------------------------- streamed == in memory
def assert_streamed_equals_in_memory(streamed, in_memory):
    for m in METRICS:
        s, r = streamed["summary"][m], in_memory["summary"][m]
        assert s["p95"] == r["p95"], m
        assert s["max"] == r["max"], m
        assert s["ci"] == r["ci"], m
        assert s["mean"] == pytest.approx(r["mean"], rel=1e-12, abs=0), m
    for key in ("G_model", "tip_world_model"):
        assert streamed[key].tobytes() == in_memory[key].tobytes(), key


@pytest.mark.parametrize("backend, n, chunk", [
    ("c", 200_000, 7_777), ("c", 100_000, 100_000), ("c", 100_000, 250_000),
    ("reference", 50_000, 6_000),
])
def test_streamed_statistics_equal_in_memory(arm_c, backend, n, chunk):
    kwargs = dict(n=n, seed=11, backend=backend, ci_method="order_statistic")
    in_memory = monte_carlo(arm_c, Q_MID, **kwargs)
    streamed = monte_carlo(arm_c, Q_MID, chunk=chunk, **kwargs)
    assert not in_memory["config"]["streamed"] and streamed["config"]["streamed"]
    assert_streamed_equals_in_memory(streamed, in_memory)
    # the p95 is that of the default (bootstrap) in-memory run, the same numbers
    bootstrap = monte_carlo(arm_c, Q_MID, n=n, seed=11, backend=backend, n_boot=20)
    assert [streamed["summary"][m]["p95"] for m in METRICS] == \
        [bootstrap["summary"][m]["p95"] for m in METRICS]


@pytest.mark.parametrize("n", [1, 2, 71, 1000])
@pytest.mark.parametrize("percentile, ci_level", [(95.0, 0.95), (50.0, 0.9), (99.9, 0.99)])
def test_streamed_equals_in_memory_small_n_other_percentiles(arm_c, n, percentile, ci_level):
    kwargs = dict(n=n, percentile=percentile, ci_level=ci_level, ci_method="order_statistic")
    assert_streamed_equals_in_memory(monte_carlo(arm_c, Q_MID, chunk=7, **kwargs),
                                     monte_carlo(arm_c, Q_MID, **kwargs))


def test_streamed_degenerate_metrics_and_bin_limit(arm_c, monkeypatch):
    """Metrics that are 0 for every sample fill one histogram bin: beyond the limit on the values
    held, a bin of one repeated value still gives its order statistics; distinct values raise."""
    kwargs = dict(n=20_000, n_boot=1, ci_method="order_statistic", **ATTITUDE_ZERO)
    in_memory = monte_carlo(arm_c, Q_MID, **kwargs)
    assert in_memory["summary"]["tip_cm"]["max"] == 0.0
    monkeypatch.setattr(mc, "_BIN_VALUES_MAX", 1000)
    assert_streamed_equals_in_memory(monte_carlo(arm_c, Q_MID, chunk=3000, **kwargs), in_memory)
    monkeypatch.setattr(mc, "_BIN_VALUES_MAX", 5)
    with pytest.raises(RuntimeError, match=r"monte_carlo: \d+ values of torque_pct lie in the "
                                           r"histogram bin \[.*\) that holds a requested order "
                                           r"statistic; .* more than 5 values in memory"):
        monte_carlo(arm_c, Q_MID, chunk=3000, **kwargs)


def test_streamed_result_layout(arm_c, monkeypatch):
    monkeypatch.setattr(mc, "STREAM_MIN_N", 1000)       # n > STREAM_MIN_N streams by default
    res = monte_carlo(arm_c, Q_MID, n=1001, n_boot=0)
    for key in ("metrics", "samples", "G_true", "tip_world_true"):
        assert res[key] is None, key
    assert res["G_model"].shape == (3,) and res["tip_world_model"].shape == (3,)
    cfg = res["config"]
    assert (cfg["streamed"], cfg["chunk"]) == (True, STREAM_CHUNK)
    assert cfg["ci_method"] == "order_statistic"
    assert "bootstrap_rng" not in cfg
    assert set(res["timing_s"]) == {"sampling", "evaluation", "bootstrap", "total"}
    for m in METRICS:
        assert set(res["summary"][m]) == {"p95", "ci", "max", "mean"}
        assert res["summary"][m]["ci"] is None
    kept = monte_carlo(arm_c, Q_MID, n=1000, n_boot=0)  # n = STREAM_MIN_N: in memory
    assert kept["metrics"]["tip_cm"].shape == (1000,)
    assert (kept["config"]["streamed"], kept["config"]["chunk"]) == (False, None)
    assert kept["config"]["ci_method"] == "bootstrap" and "bootstrap_rng" in kept["config"]
    assert "order-statistic 95 % interval" in format_summary(monte_carlo(arm_c, Q_MID, n=1001))


def test_convergence_helper_streams(arm_c):
    streamed = p95_convergence(arm_c, Q_MID, ns=(500, 30_000), chunk=4000)
    in_memory = p95_convergence(arm_c, Q_MID, ns=(500, 30_000), n_boot=0)
    for m in METRICS:
        p95 = [s["p95"] for s in streamed["summary"][m]]
        assert p95 == [s["p95"] for s in in_memory["summary"][m]], m
        assert all(s["ci"][0] <= s["p95"] <= s["ci"][1] for s in streamed["summary"][m])


# ---------------------------------------------------------------- order-statistic interval
def test_order_statistic_interval_is_at_the_binomial_ranks(arm_c):
    n = 5000
    res = monte_carlo(arm_c, Q_MID, n=n, ci_method="order_statistic")
    assert res["config"]["ci_method"] == "order_statistic" and not res["config"]["streamed"]
    low, high = binomial_ranks(n, 0.95, 0.95)
    assert (low, high) == mc._order_statistic_ranks(n, 95.0, 0.95)
    bootstrap = monte_carlo(arm_c, Q_MID, n=n, n_boot=50)
    for m in METRICS:
        xs = np.sort(res["metrics"][m])
        assert res["summary"][m]["ci"] == (xs[low - 1], xs[high - 1]), m
        assert res["summary"][m]["p95"] == bootstrap["summary"][m]["p95"] == np.percentile(xs, 95)


@pytest.mark.parametrize("n", [1, 2, 50, 72, 1000, 10**9])
def test_order_statistic_rank_convention(n):
    """l = min k with P(B <= k) >= a, u = (min k with P(B <= k) >= 1 - a) + 1, both in [1, n]."""
    p, c = 0.95, 0.95
    a = (1 - c) / 2
    low, high = mc._order_statistic_ranks(n, 100 * p, c)
    assert 1 <= low <= high <= n
    if binom.ppf(a, n, p) >= 1:
        assert binom.cdf(low - 1, n, p) < a <= binom.cdf(low, n, p)
    if binom.ppf(1 - a, n, p) + 1 <= n:      # unclipped: the coverage guarantee holds
        assert binom.cdf(high - 2, n, p) < 1 - a <= binom.cdf(high - 1, n, p)
        assert binom.cdf(high - 1, n, p) - binom.cdf(low - 1, n, p) >= c
    else:                                     # n < 72: u clipped to n, the sample maximum
        assert n < 72 and high == n


def test_order_statistic_interval_coverage():
    """Uniform(0, 1): the true 0.95 quantile is 0.95; coverage >= 0.95 within Monte Carlo error,
    and equal to the exact binomial coverage P(l <= B <= u - 1)."""
    n, trials, p = 200, 4000, 0.95
    x = np.random.default_rng(3).random((n, trials))           # one sample per column
    iv = order_statistic_interval(x, 95.0, 0.95)
    hits = (iv["ci_low"] <= p) & (p <= iv["ci_high"])
    low, high = iv["ranks"]
    exact = binom.cdf(high - 1, n, p) - binom.cdf(low - 1, n, p)
    se = np.sqrt(exact * (1 - exact) / trials)
    assert exact >= 0.95
    assert abs(hits.mean() - exact) < 4 * se
    assert hits.mean() >= 0.95 - 3 * np.sqrt(0.95 * 0.05 / trials)
    np.testing.assert_array_equal(iv["estimate"], np.percentile(x, 95, axis=0))
    one = order_statistic_interval(x[:, 0])
    assert (one["ci_low"], one["ci_high"]) == (iv["ci_low"][0], iv["ci_high"][0])


# ---------------------------------------------------------------- arguments, progress, interruption
def test_bootstrap_rejected_when_streaming(arm_c, monkeypatch):
    with pytest.raises(ValueError, match=r"ci_method: 'bootstrap' needs all n samples in memory "
                                         r".*\(chunk = 1000 is given\); use "
                                         r"ci_method='order_statistic'"):
        monte_carlo(arm_c, Q_MID, n=5000, chunk=1000, ci_method="bootstrap")
    monkeypatch.setattr(mc, "STREAM_MIN_N", 100)
    with pytest.raises(ValueError, match=r"ci_method: 'bootstrap' .*\(n = 101 > STREAM_MIN_N = "
                                         r"100\)"):
        monte_carlo(arm_c, Q_MID, n=101, ci_method="bootstrap")


@pytest.mark.parametrize("kwargs, message", [
    (dict(ci_method="exact"), r"ci_method: expected one of 'auto', 'bootstrap', 'order_statistic', "
                              r"got 'exact'"),
    (dict(chunk=0), r"chunk: must be an integer >= 1, got 0"),
    (dict(chunk=1.5), r"chunk: expected an integer >= 1"),
    (dict(progress="stderr"), r"progress: expected a callable progress\(done, total, stage\) or "
                              r"None, got str"),
])
def test_bad_streaming_arguments(arm_c, kwargs, message):
    with pytest.raises(ValueError, match=message):
        monte_carlo(arm_c, Q_MID, n=100, **kwargs)


def test_progress_reports_each_chunk_of_both_passes(arm_c):
    calls = []
    monte_carlo(arm_c, Q_MID, n=50_000, chunk=12_000, progress=lambda *a: calls.append(a))
    done = [12_000, 24_000, 36_000, 48_000, 50_000]
    assert calls == ([(d, 50_000, "pass 1/2") for d in done]
                     + [(d, 50_000, "pass 2/2") for d in done])
    monte_carlo(arm_c, Q_MID, n=5000, progress=lambda *a: calls.append(a))    # in memory
    assert len(calls) == 2 * len(done)


def test_keyboard_interrupt_from_progress_propagates(arm_c):
    def interrupt(done, total, stage):
        if stage == "pass 2/2" and done > 10_000:
            raise KeyboardInterrupt

    kwargs = dict(n=40_000, chunk=10_000)
    with pytest.raises(KeyboardInterrupt):
        monte_carlo(arm_c, Q_MID, progress=interrupt, **kwargs)
    # nothing is left behind: the next run is the same as an uninterrupted one
    again = monte_carlo(arm_c, Q_MID, **kwargs)
    assert again["summary"] == monte_carlo(arm_c, Q_MID, **kwargs)["summary"]


# ---------------------------------------------------------------- memory
MEMORY_LIMIT = 100e6   # bytes traced at the peak


def traced_peak(fn):
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_streamed_memory_is_bounded(arm_c):
    """3e6 samples in chunks of 1e5 stay below the limit; the in-memory path (~310 bytes per
    sample) exceeds it already at a sixth of that n, so the check can fail."""
    streamed = traced_peak(lambda: monte_carlo(arm_c, Q_MID, n=3_000_000, chunk=100_000))
    in_memory = traced_peak(lambda: monte_carlo(arm_c, Q_MID, n=500_000, n_boot=0))
    assert streamed < MEMORY_LIMIT < in_memory, (streamed, in_memory)
