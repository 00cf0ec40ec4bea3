package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.NearestNeighborInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;

/**
 * The paper's claims (its §8 as the project reads them), one test each, on reduced grids of the
 * paper's protocol (1000 learning and 200 exploitation cycles, ε = 1, w_endo = 0.1, goals uniform
 * over the area). A test name says whether its claim reproduces; a claim that does not is tested
 * for what is measured instead ({@code experiments/REPRODUCTION.md} says which).
 *
 * <p>Every comparison is paired: episode e of every cell has the seed
 * {@code SeededRandom.derive(BASE_SEED, e)}, so the compared cells answer the same goals and, for
 * the same arm, learn from the same postures (a longer training continues the same postures). A
 * difference is asserted on the per-episode differences d_e, by their mean and standard error
 * SE: "above t" means mean − 2 SE &gt; t, "within b" means |mean| + 2 SE &lt; b. Bounds are set in
 * points of the goal error (% of the reach diameter, about 1.5 for these cells).
 *
 * <p>Margins. The bounds were chosen on base seeds 3, 11 and 77 and checked, by running this class
 * with {@code -Dcnl.claims.seed=N} ({@code mvn -o -q test -Dtest=PaperClaimsTest -Dcnl.claims.seed=N}),
 * at N = 2026 (the default), 3, 11, 77, 5 and 101: at each of them every mean lay at least 3.6
 * standard errors beyond its bound, 2 of which the assertion requires (the tightest: claim 1's
 * 20 and 30 joints above 10 joints; most are 5 to 30 standard errors clear). The class needs about
 * a minute of processor time, half of it in wall time on two cores.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class PaperClaimsTest {

    /** The base seed of every episode; {@code -Dcnl.claims.seed=N} reruns the claims on others. */
    private static final long BASE_SEED = Long.getLong("cnl.claims.seed", 2026);
    /** Standard errors an assertion must clear its bound by. */
    private static final double SE_MARGIN = 2;
    /** Episodes per cell without cooperation and for the cheap cells of 2 and 3 joints. */
    private static final int MANY = 16;
    /** Episodes per cooperative cell of 6 joints and more. */
    private static final int FEW = 8;
    /** Episodes per cell at k_N 16 for 2 and 3 joints: slow cells, with margins of 7 SE and more. */
    private static final int SLOW = 6;
    private static final double RHO = 0.03;

    private final ExecutorService pool = Executors.newFixedThreadPool(Runtime.getRuntime().availableProcessors());
    private final Map<String, Future<Outcome>> episodes = new HashMap<>();

    @AfterAll
    void shutdown() {
        pool.shutdownNow();
    }

    /** What a comparison needs of one episode: its seed, goal error (%) and counters. */
    private record Outcome(long seed, double errorPercent, double endogenous, double neighborhood) {

        static Outcome of(EpisodeParameters p, EpisodeOutcome r) {
            return new Outcome(p.seed(), 100 * r.meanError(), r.learner().endogenousKept(),
                    r.learner().meanNeighborhoodSize());
        }
    }

    /** The episodes of one cell, submitted at once and awaited when read. */
    private record Cell(String name, List<Future<Outcome>> futures) {

        List<Outcome> outcomes() {
            List<Outcome> out = new ArrayList<>(futures.size());
            try {
                for (Future<Outcome> f : futures) {
                    out.add(f.get());
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IllegalStateException(e);
            } catch (ExecutionException e) {
                throw new IllegalStateException(e.getCause());
            }
            return out;
        }

        double meanEndogenous() {
            return outcomes().stream().mapToDouble(Outcome::endogenous).average().orElseThrow();
        }

        double meanNeighbourhood() {
            return outcomes().stream().mapToDouble(Outcome::neighborhood).average().orElseThrow();
        }
    }

    private synchronized Future<Outcome> episode(String key, Callable<Outcome> work) {
        return episodes.computeIfAbsent(key, k -> pool.submit(work));
    }

    private static long seed(int e) {
        return SeededRandom.derive(BASE_SEED, e);
    }

    /** The learner on {@code train} postures of an arm of {@code joints}; episodes share their cache. */
    private Cell learner(int joints, double rho, double kN, int train, int count) {
        List<Future<Outcome>> futures = new ArrayList<>();
        for (int e = 0; e < count; e++) {
            EpisodeParameters p = EpisodeParameters.builder().joints(joints).precisionRange(rho)
                    .neighborhoodMultiplier(kN).trainingCycles(train).seed(seed(e)).build();
            futures.add(episode("learner " + p, () -> Outcome.of(p, LearningEpisode.run(p))));
        }
        return new Cell(joints + " joints, ρ " + rho + ", k_N " + kN + ", " + train + " situations", futures);
    }

    private Cell learner(int joints, double kN, int count) {
        return learner(joints, RHO, kN, 1000, count);
    }

    /** Nearest neighbour on the very postures and goals of {@link #learner} with 1000 situations. */
    private Cell nearestNeighbour(int joints, int count) {
        List<Future<Outcome>> futures = new ArrayList<>();
        for (int e = 0; e < count; e++) {
            int episode = e;
            futures.add(episode("nearest " + joints + "/" + e, () -> {
                ComparisonEpisode data = ComparisonEpisode.create(PlanarArm.equalSegments(joints),
                        seed(episode), 1000, 200, GoalSampling.AREA);
                return new Outcome(data.seed(),
                        100 * data.evaluate(new NearestNeighborInverseModel()).get(ComparisonEpisode.MEAN_ERROR), 0, 0);
            }));
        }
        return new Cell(joints + " joints, nearest neighbour", futures);
    }

    /** Per-episode differences of goal error (points of %) between paired cells. */
    private record Paired(String what, double[] d) {

        static Paired of(Cell a, Cell b) {
            return mean(a.name() + " minus " + b.name(), List.of(a), b);
        }

        /** The mean of the cells {@code as}, episode by episode, minus {@code b}. */
        static Paired mean(String what, List<Cell> as, Cell b) {
            List<Outcome> base = b.outcomes();
            double[] d = new double[base.size()];
            for (Cell a : as) {
                List<Outcome> outcomes = a.outcomes();
                if (outcomes.size() != d.length) {
                    throw new IllegalStateException(what + ": cells of different sizes");
                }
                for (int e = 0; e < d.length; e++) {
                    if (outcomes.get(e).seed() != base.get(e).seed()) {
                        throw new IllegalStateException(what + ": cells are not paired");
                    }
                    d[e] += outcomes.get(e).errorPercent() / as.size();
                }
            }
            for (int e = 0; e < d.length; e++) {
                d[e] -= base.get(e).errorPercent();
            }
            return new Paired(what, d);
        }

        double mean() {
            return Arrays.stream(d).average().orElseThrow();
        }

        double standardError() {
            double m = mean();
            double s = Arrays.stream(d).map(x -> (x - m) * (x - m)).sum() / (d.length - 1);
            return Math.sqrt(s / d.length);
        }

        String describe() {
            return String.format(Locale.ROOT, "%s (base seed %d): mean %.4f, SE %.4f over %d paired episodes %s",
                    what, BASE_SEED, mean(), standardError(), d.length, Arrays.toString(d));
        }

        /** The mean exceeds {@code threshold} by more than {@link #SE_MARGIN} standard errors. */
        void assertAbove(double threshold) {
            assertTrue(mean() - SE_MARGIN * standardError() > threshold, "should be above " + threshold + ": "
                    + describe());
        }

        /** The mean is below {@code threshold} by more than {@link #SE_MARGIN} standard errors. */
        void assertBelow(double threshold) {
            assertTrue(mean() + SE_MARGIN * standardError() < threshold, "should be below " + threshold + ": "
                    + describe());
        }

        /** The mean is within ±{@code bound}, {@link #SE_MARGIN} standard errors included. */
        void assertWithin(double bound) {
            assertTrue(Math.abs(mean()) + SE_MARGIN * standardError() < bound, "should be within ±" + bound
                    + ": " + describe());
        }
    }

    /**
     * Claim 1 (Fig. 5, k_N = 0) does not reproduce. Without cooperation the learner is a
     * nearest-neighbour table: on the same postures and goals its error is that of nearest
     * neighbour within 0.03 points from 3 joints on (measured 0.01-0.02 above it) and within 0.12
     * at 2 joints (measured 0.03-0.05 above: there some contexts hold several situations), so the
     * shape of the curve is nearest neighbour's own: 3 joints, not 2, give the lowest error; the
     * error rises from 3 to 10 joints and keeps rising at 20 and 30 instead of falling. ρ = 1 % does
     * not lower the error at 3 and 6 joints (within 0.03 points); at 2 joints its gain is below 0.1
     * points (measured 0.01-0.04).
     */
    @Test
    void claim1_fig5_doesNotReproduce_theLearnerWithoutCooperationIsNearestNeighbourThreeJointsLowestNoFallAfterTen() {
        Map<Integer, Cell> learner = new HashMap<>();
        Map<Integer, Cell> nearest = new HashMap<>();
        for (int joints : new int[] {2, 3, 6, 10, 20, 30}) {
            learner.put(joints, learner(joints, 0, MANY));
            nearest.put(joints, nearestNeighbour(joints, MANY));
        }
        Map<Integer, Cell> finer = new HashMap<>();
        for (int joints : new int[] {2, 3, 6}) {
            finer.put(joints, learner(joints, 0.01, 0, 1000, MANY));
        }
        Paired.of(learner.get(2), nearest.get(2)).assertWithin(0.12);
        for (int joints : new int[] {3, 6, 10, 20, 30}) {
            Paired.of(learner.get(joints), nearest.get(joints)).assertWithin(0.03);
        }
        Paired.of(learner.get(2), learner.get(3)).assertAbove(0);
        Paired.of(learner.get(10), learner.get(3)).assertAbove(0);
        Paired.mean("20 and 30 joints minus 10 joints, k_N 0", List.of(learner.get(20), learner.get(30)),
                learner.get(10)).assertAbove(0);
        Paired.of(finer.get(2), learner.get(2)).assertWithin(0.1);
        Paired.of(finer.get(3), learner.get(3)).assertWithin(0.03);
        Paired.of(finer.get(6), learner.get(6)).assertWithin(0.03);
    }

    /**
     * Claim 2 (Fig. 6, ρ = 3 %) reproduces: for 2, 3 and 6 joints the error falls as the
     * neighbourhood grows, to a minimum (2 joints at k_N 4, 3 joints at k_N 8: by more than 0.15
     * points; 6 joints at k_N 8: by more than 0.05); for 2 and 3 joints it rises again at k_N 16
     * (by more than 0.15 points).
     */
    @Test
    void claim2_fig6_reproduces_errorFallsWithTheNeighbourhoodToAMinimumThenRisesForTwoAndThreeJoints() {
        Cell two0 = learner(2, 0, FEW);
        Cell two4 = learner(2, 4, FEW);
        Cell two16 = learner(2, 16, SLOW);
        Cell three0 = learner(3, 0, FEW);
        Cell three8 = learner(3, 8, FEW);
        Cell three16 = learner(3, 16, SLOW);
        Cell six0 = learner(6, 0, MANY);
        Cell six8 = learner(6, 8, MANY);
        Paired.of(two0, two4).assertAbove(0.15);
        Paired.of(two16, learner(2, 4, SLOW)).assertAbove(0.15);
        Paired.of(three0, three8).assertAbove(0.15);
        Paired.of(three16, learner(3, 8, SLOW)).assertAbove(0.15);
        Paired.of(six0, six8).assertAbove(0.05);
    }

    /**
     * Claim 3 (Fig. 7, ρ = 3 %) does not reproduce for 10 joints and reproduces for 20 and 30:
     * from 10 joints on cooperation does not change the error beyond noise (within 0.03 points,
     * 2 % of it), even with neighbourhoods that hold tens of contexts and give thousands of
     * endogenous situations (10 joints at k_N 10, 20 at k_N 12, 30 at k_N 14; at k_N 8 the
     * neighbourhood of 20 and 30 joints is nearly empty and the test would say nothing).
     */
    @Test
    void claim3_fig7_doesNotReproduceForTenJoints_cooperationChangesNoErrorFromTenJointsOn() {
        Cell ten = learner(10, 10, FEW);
        Cell twenty = learner(20, 12, FEW);
        Cell thirty = learner(30, 12, FEW);
        Cell ten0 = learner(10, 0, FEW);
        Cell twenty0 = learner(20, 0, FEW);
        Cell thirty0 = learner(30, 0, FEW);
        for (Cell cooperative : List.of(ten, twenty, thirty)) {
            assertTrue(cooperative.meanNeighbourhood() > 5 && cooperative.meanEndogenous() > 5000,
                    cooperative.name() + ": cooperation acts, neighbourhood " + cooperative.meanNeighbourhood()
                            + ", endogenous situations " + cooperative.meanEndogenous());
        }
        Paired.of(ten0, ten).assertWithin(0.03);
        Paired.of(twenty0, twenty).assertWithin(0.03);
        Paired.of(thirty0, thirty).assertWithin(0.03);
    }

    /**
     * Claim 4 (Figs. 8-9) reproduces in part. Endogenous situations grow with k_N and are fewer at
     * higher dimension; at 6 joints more of them lower the error up to an optimum (k_N 8), past
     * which (k_N 12) they raise it again, as for 2 and 3 joints; at 10 joints they do not lower it
     * (within 0.03 points, as claim 3); at 20 and 30 they do not help (claim 3).
     */
    @Test
    void claim4_figs8to9_partlyReproduces_endogenousGrowWithKnFewerAtHigherDimensionHelpSixJointsOnlyUpToAnOptimum() {
        Cell three2 = learner(3, 2, FEW);
        Cell three4 = learner(3, 4, FEW);
        Cell three8 = learner(3, 8, FEW);
        Cell two8 = learner(2, 8, FEW);
        Cell six0 = learner(6, 0, MANY);
        Cell six8 = learner(6, 8, MANY);
        Cell six12 = learner(6, 12, FEW);
        Cell ten0 = learner(10, 0, FEW);
        Cell ten8 = learner(10, 8, FEW);
        Cell ten10 = learner(10, 10, FEW);
        Cell twenty8 = learner(20, 8, FEW);
        double[] growing = {three2.meanEndogenous(), three4.meanEndogenous(), three8.meanEndogenous()};
        assertTrue(growing[0] < growing[1] && growing[1] < growing[2],
                "3 joints: endogenous situations grow with k_N 2, 4, 8: " + Arrays.toString(growing));
        double[] byDimension = {two8.meanEndogenous(), six8.meanEndogenous(), ten8.meanEndogenous(),
            twenty8.meanEndogenous()};
        assertTrue(byDimension[0] > byDimension[1] && byDimension[1] > byDimension[2]
                && byDimension[2] > byDimension[3],
                "k_N 8: fewer endogenous situations at 2, 6, 10, 20 joints: " + Arrays.toString(byDimension));
        Paired.of(six0, six8).assertAbove(0.05);
        Paired.of(six12, learner(6, 8, FEW)).assertAbove(0.03);
        Paired.of(ten0, ten10).assertWithin(0.03);
    }

    /**
     * Claim 5 (abstract, conclusion) reproduces for 2 and 3 joints: with cooperation 1000
     * exogenous situations give a lower error than 1400 without (the first 1000 postures and the
     * goals are the same in both). At 6 joints it does not: k_N 0 with 1400 situations beats k_N 8
     * with 1000, so cooperation saves less than 400 of 1400 there.
     */
    @Test
    void claim5_reproducesForTwoAndThreeJoints_cooperationWithAThousandSituationsBeatsFourteenHundredWithout() {
        Cell two = learner(2, RHO, 4, 1000, MANY);
        Cell twoMore = learner(2, RHO, 0, 1400, MANY);
        Cell three = learner(3, RHO, 6, 1000, MANY);
        Cell threeMore = learner(3, RHO, 0, 1400, MANY);
        Cell six = learner(6, RHO, 8, 1000, FEW);
        Cell sixMore = learner(6, RHO, 0, 1400, FEW);
        Paired.of(twoMore, two).assertAbove(0);
        Paired.of(threeMore, three).assertAbove(0);
        Paired.of(sixMore, six).assertBelow(0);
    }
}
