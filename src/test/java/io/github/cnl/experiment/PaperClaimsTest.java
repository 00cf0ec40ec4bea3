package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.arm.ExperienceParameters;
import io.github.cnl.arm.ExperienceResult;
import io.github.cnl.arm.LearningExperience;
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
}
