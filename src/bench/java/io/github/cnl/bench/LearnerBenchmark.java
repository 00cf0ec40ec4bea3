package io.github.cnl.bench;

import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test): learning cycles per second and exploitation latency of the
 * learner on the arm task, after 1000 and after 100 000 situations, for n = 3 and n = 31 perceptions
 * (2 and 30 joints) and k_N = 0 and 8, ρ = 3 %.
 *
 * <p>Run with {@code mvn -q -DskipTests test-compile exec:java@bench}; options as system properties:
 * {@code -Dbench.joints=2,30 -Dbench.kn=0,8 -Dbench.long=100000 -Dbench.window=500}. Each measure
 * times a window of cycles after the learner has seen the given number of situations, on one
 * thread, after a warm-up run that lets the JIT compile the hot path.
 */
public final class LearnerBenchmark {

    private LearnerBenchmark() {
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        int[] joints = ints(System.getProperty("bench.joints", "2,30"));
        int[] kns = ints(System.getProperty("bench.kn", "0,8"));
        int longRun = Integer.parseInt(System.getProperty("bench.long", "100000"));
        int window = Integer.parseInt(System.getProperty("bench.window", "500"));
        warmUp(window);
        System.out.println("joints n  k_N  after    contexts  cycles/s   mean cycle (us)  exploit (us)");
        for (int j : joints) {
            for (int kn : kns) {
                Run run = new Run(j, kn);
                for (int after : new int[] {1000, longRun}) {
                    run.learnUntil(after);
                    double cycleSeconds = run.timeCycles(window);
                    double exploitSeconds = run.timeExploitations(window);
                    System.out.printf(Locale.ROOT, "%6d %2d %4d %7d %9d %10.0f %16.1f %13.1f%n", j, j + 1, kn, after,
                            run.learner.statistics().contextsAlive(), 1 / cycleSeconds, cycleSeconds * 1e6,
                            exploitSeconds * 1e6);
                }
            }
        }
    }

    private static void warmUp(int window) {
        Run run = new Run(3, 8);
        run.learnUntil(3000);
        run.timeCycles(window);
        run.timeExploitations(window);
    }

    private static int[] ints(String list) {
        String[] parts = list.split(",");
        int[] v = new int[parts.length];
        for (int i = 0; i < parts.length; i++) {
            v[i] = Integer.parseInt(parts[i].trim());
        }
        return v;
    }

    /** One learner on the arm task with its exploration and goal streams. */
    private static final class Run {
        final PlanarArm arm;
        final InverseKinematicsTask task;
        final Exploration exploration;
        final SeededRandom goals;
        final ContextLearner learner;
        long seen;

        Run(int joints, int kn) {
            arm = PlanarArm.equalSegments(joints, 50);
            task = new InverseKinematicsTask(arm);
            exploration = new Exploration(joints, new SeededRandom(SeededRandom.derive(1, joints, kn)));
            goals = new SeededRandom(SeededRandom.derive(2, joints, kn));
            learner = new ContextLearner(LearnerConfig.builder().perceptions(task.perceptions()).errorMargin(1)
                    .precisionRange(0.03).neighborhoodMultiplier(kn).seed(3).build());
        }

        void learnOne() {
            double[] posture = exploration.nextPosture();
            learner.learn(task.perceptions(posture), task.oracle(posture));
            seen++;
        }

        void learnUntil(long count) {
            while (seen < count) {
                learnOne();
            }
        }

        /** @return seconds per cycle over the window (the cycles are learnt for real) */
        double timeCycles(int window) {
            double[][] p = new double[window][];
            double[] o = new double[window];
            for (int k = 0; k < window; k++) {
                double[] posture = exploration.nextPosture();
                p[k] = task.perceptions(posture);
                o[k] = task.oracle(posture);
            }
            long t0 = System.nanoTime();
            for (int k = 0; k < window; k++) {
                learner.learn(p[k], o[k]);
            }
            long t1 = System.nanoTime();
            seen += window;
            return (t1 - t0) / 1e9 / window;
        }

        /** @return seconds per exploitation with the goal's (x, y) */
        double timeExploitations(int count) {
            int[] given = InverseKinematicsTask.goalIndices();
            double[][] g = new double[count][];
            for (int k = 0; k < count; k++) {
                Point2 goal = arm.reachableZone().sample(GoalSampling.AREA, goals);
                g[k] = new double[] {goal.x(), goal.y()};
            }
            double sink = 0;
            long t0 = System.nanoTime();
            for (int k = 0; k < count; k++) {
                sink += learner.exploit(given, g[k]).prediction();
            }
            long t1 = System.nanoTime();
            if (sink == 42.4242) {
                System.out.println();
            }
            return (t1 - t0) / 1e9 / count;
        }
    }
}
