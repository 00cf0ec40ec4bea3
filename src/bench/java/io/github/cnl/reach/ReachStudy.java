package io.github.cnl.reach;

import io.github.cnl.bench.Stats;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.NearestNeighborInverseModel;
import java.util.Locale;

/**
 * The measurement harness of the Jacobian exploitation (not a test): mean goal error in % of the
 * reach diameter, planar arms of equal segments, the paper's exploration, area-uniform goals, on the
 * comparisons' seed plan ({@link ReachEpisode}); mean ± standard error over episodes of each
 * episode's mean. Methods: nearest neighbour, the paper's exploitation (the context learner with
 * the best k_N of each arm, as in the baselines preset), the Jacobian open loop from the contexts of
 * the forward model and from the stored samples, and the closed loop (contexts, both learners
 * learning every execution) after 1, 2, 3 and 5 attempts of a 5-attempt loop.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.reach.ReachStudy
 * -Dexec.classpathScope=test}; options as system properties: {@code -Dreach.joints=2,3,6,10,20,30
 * -Dreach.episodes=5 -Dreach.seed=0 -Dreach.train=1000 -Dreach.goals=200}.
 */
public final class ReachStudy {

    private static final int ATTEMPTS = 5;

    private ReachStudy() {
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        int[] joints = Stats.ints(System.getProperty("reach.joints", "2,3,6,10,20,30"));
        int episodes = Integer.getInteger("reach.episodes", 5);
        long base = Long.getLong("reach.seed", 0);
        int training = Integer.getInteger("reach.train", 1000);
        int goals = Integer.getInteger("reach.goals", 200);
        System.out.printf(Locale.ROOT, "base seed %d, %d episodes, %d postures, %d goals; E_T in %% of the diameter%n",
                base, episodes, training, goals);
        System.out.println("| joints | nearest neighbour | paper (k_N) | jacobian, contexts | jacobian, samples"
                + " | closed loop 1 | 2 | 3 | 5 | s |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|");
        for (int n : joints) {
            long t0 = System.nanoTime();
            double[][] e = new double[9][episodes];
            double kN = paperNeighbourhood(n);
            for (int x = 0; x < episodes; x++) {
                ReachEpisode ex = new ReachEpisode(n, training, goals, ReachEpisode.seed(base, n, x));
                e[0][x] = ex.meanError(new NearestNeighborInverseModel());
                e[1][x] = ex.meanError(new LearnerInverseModel("learner", ex.arm, ex.paperParameters(kN)));
                Reacher contexts = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(ex.forwardSeed()))
                        .build();
                ex.train(contexts);
                e[2][x] = ex.meanOpenLoopError(contexts);
                Reacher samples = Reacher.builder(n, 2).jacobians(Reacher.JacobianSource.SAMPLES).build();
                ex.train(samples);
                e[3][x] = ex.meanOpenLoopError(samples);
                Reacher loop = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(ex.forwardSeed()))
                        .inverseLearner(ex.paperParameters(kN))
                        .reach(ReachSettings.builder().attempts(ATTEMPTS).build()).build();
                ex.train(loop);
                double[] closed = ex.meanClosedLoopErrors(loop, ATTEMPTS);
                e[4][x] = closed[0];
                e[5][x] = closed[1];
                e[6][x] = closed[2];
                e[7][x] = closed[4];
            }
            System.out.printf(Locale.ROOT, "| %d | %s | %s (%.0f) | %s | %s | %s | %s | %s | %s | %.0f |%n", n,
                    Stats.percent(e[0]), Stats.percent(e[1]), kN, Stats.percent(e[2]), Stats.percent(e[3]),
                    Stats.percent(e[4]), Stats.percent(e[5]), Stats.percent(e[6]), Stats.percent(e[7]),
                    (System.nanoTime() - t0) / 1e9);
        }
    }

    /** @return the best k_N of the paper's learner per arm, as the baselines preset gives it (8 otherwise) */
    static double paperNeighbourhood(int joints) {
        return switch (joints) {
            case 2 -> 4;
            case 3, 30 -> 6;
            case 10 -> 10;
            case 20 -> 12;
            default -> 8;
        };
    }
}
