package io.github.cnl.bench;

import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.reach.ClosedLoop;
import io.github.cnl.tasks.reach.ForwardModel;
import io.github.cnl.tasks.reach.ReachSettings;
import io.github.cnl.tasks.reach.Reacher;
import io.github.cnl.tasks.reach.ReachableShell;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test): time per goal of the Jacobian exploitation on one thread,
 * after 1000 training postures and a warm-up that lets the JIT compile the hot paths. The open loop
 * plans goals on a fixed learner (nothing is learnt); the closed loop executes, learns and corrects,
 * so its time includes one learning cycle of each learner (two coordinates of the forward model and
 * the paper's inverse learner) per execution.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.ReachBenchmark
 * -Dexec.classpathScope=test}; options: {@code -Dreach.joints=30 -Dreach.goals=1000 -Dreach.attempts=3
 * -Dreach.seed=0}.
 */
public final class ReachBenchmark {

    private ReachBenchmark() {
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        int[] joints = Stats.ints(System.getProperty("reach.joints", "30"));
        int goals = Integer.getInteger("reach.goals", 1000);
        int attempts = Integer.getInteger("reach.attempts", 3);
        long base = Long.getLong("reach.seed", 0);
        measure(6, 400, attempts, base + 1);
        System.out.println("joints  open loop (us/goal)  closed loop, " + attempts + " attempts (us/goal)  contexts");
        for (int n : joints) {
            double[] t = measure(n, goals, attempts, base);
            System.out.printf(Locale.ROOT, "%6d %20.0f %36.0f %9.0f%n", n, t[0], t[1], t[2]);
        }
    }

    /** @return microseconds per goal of the open loop and of the closed loop, and the contexts at the end */
    private static double[] measure(int n, int goals, int attempts, long base) {
        ReachExperience ex = new ReachExperience(n, 1000, goals, ReachExperience.seed(base, n, 0));
        Reacher open = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(ex.forwardSeed())).build();
        ex.train(open);
        double sink = 0;
        long t0 = System.nanoTime();
        for (Point2 g : ex.goals) {
            sink += open.openLoop().solve(new double[] {g.x(), g.y()})[0];
        }
        long t1 = System.nanoTime();
        Reacher closed = Reacher.builder(n, 2).forwardModel(ForwardModel.Settings.defaults(ex.forwardSeed()))
                .inverseLearner(ex.paperParameters(ReachStudy.paperNeighbourhood(n)))
                .reach(ReachSettings.builder().attempts(attempts).build()).build();
        ex.train(closed);
        ClosedLoop loop = closed.closedLoop(ex.arm::position, ReachableShell.of(ex.arm));
        long t2 = System.nanoTime();
        for (Point2 g : ex.goals) {
            sink += loop.reach(new double[] {g.x(), g.y()}).finalError();
        }
        long t3 = System.nanoTime();
        if (sink == 42.4242) {
            System.out.println();
        }
        return new double[] {(t1 - t0) / 1e3 / goals, (t3 - t2) / 1e3 / goals,
            closed.forwardModel().orElseThrow().contexts(0).size()};
    }
}
