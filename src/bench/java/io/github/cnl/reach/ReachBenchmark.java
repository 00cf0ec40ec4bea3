package io.github.cnl.reach;

import io.github.cnl.bench.Stats;
import io.github.cnl.tasks.arm.Point2;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.List;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test): time per goal of the Jacobian exploitation on one thread,
 * after 1000 training postures and a warm-up that lets the JIT compile the hot paths, with the
 * defaults of {@link ReachSettings} and {@link FitSettings} and the Jacobians from the forward
 * model's contexts. The open loop plans goals on fixed learners (nothing is learnt). The closed loop
 * executes, learns and corrects: its time includes one learning cycle of each learner per execution
 * (the forward model's learner, of d outputs, and the paper's inverse learner), and the Jacobians
 * include bringing the view of the forward model's contexts up to date after those cycles; both
 * parts are reported apart. Each time is given as wall time and as the thread's CPU time, which a
 * machine shared with other work inflates less.
 *
 * <p>With {@code -Dreach.provider=samples} the Jacobians come from the stored samples instead and no
 * forward model is learnt: what the loop itself costs beside the learners.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.reach.ReachBenchmark
 * -Dexec.classpathScope=test}; options: {@code -Dreach.joints=30 -Dreach.goals=1000 -Dreach.attempts=3
 * -Dreach.seed=0 -Dreach.provider=contexts}.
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
        measure(30, 200, attempts, base + 1);
        System.out.println("microseconds per goal, wall (thread CPU)");
        System.out.println("joints | open loop | closed loop, " + attempts + " attempts | of which learning | of which Jacobians");
        for (int n : joints) {
            double[] t = measure(n, goals, attempts, base);
            System.out.printf(Locale.ROOT, "%6d | %.0f (%.0f) | %.0f (%.0f) | %.0f | %.0f%n", n, t[0], t[4], t[1], t[5], t[2],
                    t[3]);
        }
    }

    /**
     * @return µs per goal: open loop; closed loop total, of which learning and Jacobians (wall); open
     *     and closed loop (thread CPU)
     */
    private static double[] measure(int n, int goals, int attempts, long base) {
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        ReachEpisode ex = new ReachEpisode(n, 1000, goals, ReachEpisode.seed(base, n, 0));
        ReachSettings settings = ReachSettings.builder().attempts(attempts).build();
        Parts open = new Parts(ex, settings);
        double sink = 0;
        long c0 = threads.getCurrentThreadCpuTime();
        long t0 = System.nanoTime();
        for (Point2 g : ex.goals) {
            sink += open.exploitation.solve(new double[] {g.x(), g.y()})[0];
        }
        long t1 = System.nanoTime();
        long c1 = threads.getCurrentThreadCpuTime();
        Parts closed = new Parts(ex, settings);
        ClosedLoop loop = new ClosedLoop(closed.exploitation, ex.arm::position, ReachableShell.of(ex.arm),
                closed.learners);
        closed.learning.nanos = 0;
        closed.jacobians.nanos = 0;
        long c2 = threads.getCurrentThreadCpuTime();
        long t2 = System.nanoTime();
        for (Point2 g : ex.goals) {
            sink += loop.reach(new double[] {g.x(), g.y()}).finalError();
        }
        long t3 = System.nanoTime();
        long c3 = threads.getCurrentThreadCpuTime();
        if (sink == 42.4242) {
            System.out.println();
        }
        return new double[] {(t1 - t0) / 1e3 / goals, (t3 - t2) / 1e3 / goals, closed.learning.nanos / 1e3 / goals,
            closed.jacobians.nanos / 1e3 / goals, (c1 - c0) / 1e3 / goals, (c3 - c2) / 1e3 / goals};
    }

    /** The reaching parts of one episode, trained, with their learning and Jacobians timed. */
    private static final class Parts {
        final Clock learning = new Clock();
        final Clock jacobians = new Clock();
        final List<ObservationLearner> learners;
        final JacobianExploitation exploitation;

        Parts(ReachEpisode ex, ReachSettings settings) {
            int n = ex.arm.joints();
            SampleStore store = new SampleStore(n, 2);
            ForwardModel model = new ForwardModel(n, 2, ForwardModel.Settings.defaults(ex.forwardSeed()));
            InverseLearner paper = new InverseLearner(n, 2, ex.paperParameters(ReachStudy.paperNeighbourhood(n)));
            for (int i = 0; i < ex.data.size(); i++) {
                double[] p = ex.data.posture(i);
                double[] x = ex.arm.position(p);
                store.learn(p, x);
                model.learn(p, x);
                paper.learn(p, x);
            }
            boolean samples = System.getProperty("reach.provider", "contexts").equals("samples");
            learners = samples ? List.of(timed(paper, learning))
                    : List.of(timed(model, learning), timed(paper, learning));
            JacobianProvider provider = samples ? new SampleJacobian(store, FitSettings.DEFAULT)
                    : new ContextJacobian(model, FitSettings.DEFAULT, ContextJacobian.Pooling.CENTRES);
            exploitation = new JacobianExploitation(store, timed(provider, jacobians), settings);
        }

        private static ObservationLearner timed(ObservationLearner l, Clock clock) {
            return (posture, position) -> {
                long t = System.nanoTime();
                l.learn(posture, position);
                clock.nanos += System.nanoTime() - t;
            };
        }

        private static JacobianProvider timed(JacobianProvider p, Clock clock) {
            return new JacobianProvider() {
                @Override
                public int joints() {
                    return p.joints();
                }

                @Override
                public int taskDimension() {
                    return p.taskDimension();
                }

                @Override
                public LocalJacobian at(double[] posture) {
                    long t = System.nanoTime();
                    LocalJacobian j = p.at(posture);
                    clock.nanos += System.nanoTime() - t;
                    return j;
                }
            };
        }
    }

    /** Accumulated nanoseconds. */
    private static final class Clock {
        long nanos;
    }
}
