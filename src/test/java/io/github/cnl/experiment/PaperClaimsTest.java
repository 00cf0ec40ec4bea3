package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.ExperienceParameters;
import io.github.cnl.tasks.arm.ExperienceResult;
import io.github.cnl.tasks.arm.LearningExperience;
import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;

/**
 * The paper's claims (ALGORITHM.md §8), one test each, on reduced grids of the paper's protocol
 * (1000 learning and 200 exploitation cycles, ε = 1, w_endo = 0.1, goals uniform over the area).
 * Compared cells use the same experience seeds (paired: the same postures and goals), so a
 * difference between cells is the effect of the parameter, not of the draw. A claim that does not
 * reproduce with this implementation is tested for what the full run
 * ({@code experiments/paper/}, {@code experiments/REPRODUCTION.md}) measured instead, and its test
 * name says so.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class PaperClaimsTest {

    private static final int EXPERIENCES = 4;
    private static final long BASE_SEED = 2026;

    private final ExecutorService pool = Executors.newFixedThreadPool(Runtime.getRuntime().availableProcessors());
    private final Map<String, List<ExperienceResult>> cache = new HashMap<>();

    @AfterAll
    void shutdown() {
        pool.shutdownNow();
    }

    /** The experiences of one cell, computed once per test class, in parallel. */
    private synchronized List<ExperienceResult> cell(int joints, double rho, double kN, int train, int experiences) {
        String key = joints + "/" + rho + "/" + kN + "/" + train + "/" + experiences;
        List<ExperienceResult> cached = cache.get(key);
        if (cached != null) {
            return cached;
        }
        List<Future<ExperienceResult>> futures = new ArrayList<>();
        for (int e = 0; e < experiences; e++) {
            ExperienceParameters p = ExperienceParameters.builder().joints(joints).precisionRange(rho)
                    .neighborhoodMultiplier(kN).trainingCycles(train).seed(SeededRandom.derive(BASE_SEED, e)).build();
            futures.add(pool.submit(() -> LearningExperience.run(p)));
        }
        List<ExperienceResult> results = new ArrayList<>();
        try {
            for (Future<ExperienceResult> f : futures) {
                results.add(f.get());
            }
        } catch (InterruptedException | ExecutionException e) {
            throw new IllegalStateException(e);
        }
        cache.put(key, results);
        return results;
    }

    private List<ExperienceResult> cell(int joints, double rho, double kN) {
        return cell(joints, rho, kN, 1000, EXPERIENCES);
    }

    /** Mean goal error of a cell, in % of the reachable diameter. */
    private static double error(List<ExperienceResult> cell) {
        return 100 * cell.stream().mapToDouble(ExperienceResult::meanError).average().orElseThrow();
    }

    private static double endogenous(List<ExperienceResult> cell) {
        return cell.stream().mapToDouble(ExperienceResult::endogenousKept).average().orElseThrow();
    }

    /** Paired differences a - b of the experiences' mean errors, in %. */
    private static double[] paired(List<ExperienceResult> a, List<ExperienceResult> b) {
        double[] d = new double[a.size()];
        for (int e = 0; e < d.length; e++) {
            if (a.get(e).parameters().seed() != b.get(e).parameters().seed()) {
                throw new IllegalStateException("cells are not paired");
            }
            d[e] = 100 * (a.get(e).meanError() - b.get(e).meanError());
        }
        return d;
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.3f %%", v);
    }

    private static void assertEveryPairedDifferencePositive(String what, double[] d) {
        for (double x : d) {
            assertTrue(x > 0, what + ": every paired difference should be > 0, got " + java.util.Arrays.toString(d));
        }
    }

    private static double mean(double[] d) {
        return java.util.Arrays.stream(d).average().orElseThrow();
    }

    /**
     * Claim 1 (Fig. 5, k_N = 0) does not reproduce: 3 joints, not 2, give the lowest error; ρ = 1 %
     * and 3 % give the same error within noise; the error rises from 3 to 10 joints but does not fall
     * back at 20. (Full run: 2 joints 1.58 / 1.57 %, 3 joints 1.44 / 1.47 %, 10 joints 1.65 / 1.70 %,
     * 20 joints 1.76 / 1.80 % at ρ = 1 / 3 %.)
     */
    @Test
    void claim1_fig5_doesNotReproduce_threeJointsBeatTwoPrecisionMakesNoDifferenceAndNoFallAfterTen() {
        for (double rho : new double[] {0.01, 0.03}) {
            double two = error(cell(2, rho, 0, 1000, 8));
            double three = error(cell(3, rho, 0, 1000, 8));
            double ten = error(cell(10, rho, 0, 1000, 8));
            assertTrue(three < two - 0.05, "ρ " + rho + ": 3 joints " + fmt(three) + " below 2 joints " + fmt(two));
            assertTrue(ten > three + 0.1, "ρ " + rho + ": the error rises to 10 joints: " + fmt(ten) + " vs " + fmt(three));
        }
        for (int joints : new int[] {2, 3}) {
            double d = mean(paired(cell(joints, 0.01, 0, 1000, 8), cell(joints, 0.03, 0, 1000, 8)));
            assertTrue(Math.abs(d) < 0.06, joints + " joints: ρ 1 % minus 3 % is " + fmt(d) + ", within noise");
        }
        double ten = error(cell(10, 0.03, 0, 1000, 8));
        double twenty = error(cell(20, 0.03, 0, 1000, 8));
        assertTrue(twenty > ten - 0.05, "no fall after 10 joints: 20 joints " + fmt(twenty) + ", 10 joints " + fmt(ten));
    }

    /**
     * Claim 2 (Fig. 6, ρ = 3 %) reproduces: for 2, 3 and 6 joints the error falls as the
     * neighbourhood grows, to a minimum; for 2 and 3 joints it rises again for large neighbourhoods.
     */
    @Test
    void claim2_fig6_reproduces_errorFallsWithTheNeighbourhoodToAMinimumThenRisesForTwoAndThreeJoints() {
        double[] fall2 = paired(cell(2, 0.03, 0), cell(2, 0.03, 4));
        double[] rise2 = paired(cell(2, 0.03, 16), cell(2, 0.03, 4));
        double[] fall3 = paired(cell(3, 0.03, 0), cell(3, 0.03, 8));
        double[] rise3 = paired(cell(3, 0.03, 16), cell(3, 0.03, 8));
        assertEveryPairedDifferencePositive("2 joints, k_N 0 minus 4", fall2);
        assertEveryPairedDifferencePositive("2 joints, k_N 16 minus 4", rise2);
        assertEveryPairedDifferencePositive("3 joints, k_N 0 minus 8", fall3);
        assertEveryPairedDifferencePositive("3 joints, k_N 16 minus 8", rise3);
        double fall6 = mean(paired(cell(6, 0.03, 0), cell(6, 0.03, 8)));
        assertTrue(fall6 > 0.03, "6 joints: k_N 0 minus 8 is " + fmt(fall6));
    }

    /**
     * Claim 3 (Fig. 7, ρ = 3 %) reproduces, weakly for 10 joints: its error falls a little with the
     * neighbourhood (full run: 1.70 % at k_N = 0, 1.64 % at k_N = 8); 20 and 30 joints are not
     * affected.
     */
    @Test
    void claim3_fig7_reproduces_tenJointsFallSlightlyTwentyAndThirtyUnaffected() {
        double fall10 = mean(paired(cell(10, 0.03, 0, 1000, 6), cell(10, 0.03, 8, 1000, 6)));
        assertTrue(fall10 > 0, "10 joints: k_N 0 minus 8 is " + fmt(fall10));
        for (int joints : new int[] {20, 30}) {
            double d = mean(paired(cell(joints, 0.03, 0, 1000, 6), cell(joints, 0.03, 8, 1000, 6)));
            assertTrue(Math.abs(d) < 0.02, joints + " joints: k_N 0 minus 8 is " + fmt(d) + ", no effect");
        }
    }

    /**
     * Claim 4 (Figs. 8-9): endogenous situations grow with k_N and are fewer at higher dimension;
     * for 6 and 10 joints more of them lower the error, up to an optimum past which (6 joints,
     * k_N = 16) it rises again, as for 2 and 3; for 20 and 30 they do not help.
     */
    @Test
    void claim4_figs8to9_reproducesUpToAnOptimum_endogenousSituationsGrowWithKnFewerAtHigherDimension() {
        double previous = -1;
        for (double kN : new double[] {2, 4, 8}) {
            double e = endogenous(cell(3, 0.03, kN));
            assertTrue(e > previous, "3 joints: endogenous situations grow with k_N, " + e + " at k_N " + kN);
            previous = e;
        }
        double two = endogenous(cell(2, 0.03, 8));
        double six = endogenous(cell(6, 0.03, 8));
        double ten = endogenous(cell(10, 0.03, 8, 1000, 6));
        double twenty = endogenous(cell(20, 0.03, 8, 1000, 6));
        assertTrue(two > six && six > ten && ten > twenty,
                "fewer at higher dimension (k_N 8): " + two + ", " + six + ", " + ten + ", " + twenty);
        assertTrue(mean(paired(cell(6, 0.03, 0), cell(6, 0.03, 8))) > 0, "6 joints: more endogenous, lower error");
        assertTrue(mean(paired(cell(10, 0.03, 0, 1000, 6), cell(10, 0.03, 8, 1000, 6))) > 0,
                "10 joints: more endogenous, lower error");
        assertTrue(mean(paired(cell(6, 0.03, 16), cell(6, 0.03, 8))) > 0,
                "6 joints: past the optimum more endogenous situations raise the error");
    }

    /**
     * Claim 5 (abstract, conclusion) reproduces for 2 and 3 joints: with cooperation 1000 exogenous
     * situations give a lower error than 1400 without (the first 1000 postures and the goals are the
     * same in both, the seeds being paired).
     */
    @Test
    void claim5_reproducesForTwoAndThreeJoints_cooperationWithAThousandSituationsBeatsFourteenHundredWithout() {
        double[] two = paired(cell(2, 0.03, 0, 1400, 6), cell(2, 0.03, 4, 1000, 6));
        double[] three = paired(cell(3, 0.03, 0, 1400, 6), cell(3, 0.03, 8, 1000, 6));
        assertTrue(mean(two) > 0.03, "2 joints: k_N 0 with 1400 minus k_N 4 with 1000 is " + fmt(mean(two)));
        assertTrue(mean(three) > 0.03, "3 joints: k_N 0 with 1400 minus k_N 8 with 1000 is " + fmt(mean(three)));
    }
}
