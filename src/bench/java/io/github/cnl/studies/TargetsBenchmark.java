package io.github.cnl.studies;

import io.github.cnl.bench.Stats;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.lang.reflect.Method;
import java.util.Arrays;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test) of the speed targets of the learner, one thread, after a
 * JIT warm-up: the wall time of one whole learning episode of the arm study (1000 training and
 * 200 exploitation cycles) at 30 joints ρ 3 % k_N 8, 2 joints k_N 8 and 2 joints k_N 16; cooperative
 * cycles per second at n = 3 perceptions k_N 8 after 1000 situations; and the cost of a cooperative
 * cycle after {@code bench.long} situations against its cost after 1000, at n = 3 and n = 31.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.studies.TargetsBenchmark
 * -Dexec.classpathScope=test}; properties: {@code -Dbench.parts=episode,cycles,ratio} (which
 * measures), {@code -Dbench.repeats=5} (episodes per configuration, the median reported),
 * {@code -Dbench.long=100000}, {@code -Dbench.ratioJoints=2,30}, {@code -Dbench.window=500},
 * {@code -Dbench.warmup=1} (unmeasured runs of each configuration first: one leaves the JIT still
 * compiling during the first measures, a few dozen measure the compiled steady state),
 * and for the learner's options {@code -Dbench.weighting=rows} and {@code -Dbench.cap=20}, set through
 * reflection so that the same harness also runs on a version of the learner without them (to
 * compare before and after in one run). Times are the thread's CPU time ({@code bench.clock=cpu}, the
 * default: on a machine shared with other work it counts only this thread's work) or wall time
 * ({@code bench.clock=wall}).
 */
public final class TargetsBenchmark {

    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();
    private static final boolean CPU = !"wall".equals(System.getProperty("bench.clock", "cpu"));

    private TargetsBenchmark() {
    }

    /** @return the current time in nanoseconds on the chosen clock */
    private static long now() {
        return CPU ? THREADS.getCurrentThreadCpuTime() : System.nanoTime();
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) throws ReflectiveOperationException {
        String parts = System.getProperty("bench.parts", "episode,cycles,ratio");
        int repeats = Integer.parseInt(System.getProperty("bench.repeats", "5"));
        int longRun = Integer.parseInt(System.getProperty("bench.long", "100000"));
        int window = Integer.parseInt(System.getProperty("bench.window", "500"));
        int[] ratioJoints = Stats.ints(System.getProperty("bench.ratioJoints", "2,30"));
        String label = System.getProperty("bench.label", "");
        int warmup = Integer.parseInt(System.getProperty("bench.warmup", "1"));
        if (parts.contains("episode")) {
            episode(label, 30, 0.03, 8, repeats, warmup);
            episode(label, 2, 0.03, 8, repeats, warmup);
            episode(label, 2, 0.03, 16, repeats, warmup);
        }
        if (parts.contains("cycles")) {
            double[] perSecond = new double[repeats];
            for (int r = -warmup; r < repeats; r++) {
                Run run = new Run(2, 8, r + 100);
                run.learnUntil(1000);
                double seconds = run.timeCycles(window);
                if (r >= 0) {
                    perSecond[r] = 1 / seconds;
                }
            }
            System.out.printf(Locale.ROOT, "%s cycles/s n=3 k_N=8 after 1000: median %.0f (%s)%n", label,
                    median(perSecond), Arrays.toString(round(perSecond)));
        }
        if (parts.contains("ratio")) {
            for (int joints : ratioJoints) {
                Run run = new Run(joints, 8, 7);
                run.learnUntil(1000);
                run.timeCycles(window);
                Run measured = new Run(joints, 8, 8);
                measured.learnUntil(1000);
                double early = measured.timeCycles(window);
                measured.learnUntil(longRun);
                double late = measured.timeCycles(window);
                System.out.printf(Locale.ROOT, "%s cycle cost n=%d k_N=8: %.1f us after 1000, %.1f us after %d"
                        + " (%d contexts): ratio %.1f%n", label, joints + 1, early * 1e6, late * 1e6, longRun,
                        measured.learner.statistics().contextsAlive(), late / early);
            }
        }
    }

    private static void episode(String label, int joints, double rho, double kn, int repeats, int warmup)
            throws ReflectiveOperationException {
        double[] seconds = new double[repeats];
        for (int r = -warmup; r < repeats; r++) {
            EpisodeParameters p = EpisodeParameters.builder().joints(joints).precisionRange(rho)
                    .neighborhoodMultiplier(kn).seed(1000 + Math.max(r, 0)).build();
            Episode e = LearningEpisode.episode(p);
            Episode configured = new Episode(options(e.learner()), e.task(), e.protocol(), e.seed());
            long t0 = now();
            configured.run();
            long t1 = now();
            if (r >= 0) {
                seconds[r] = (t1 - t0) / 1e9;
            }
        }
        System.out.printf(Locale.ROOT, "%s episode %d joints rho %.2f k_N %.0f: median %.4f s (%s)%n", label,
                joints, rho, kn, median(seconds), Arrays.toString(round(seconds)));
    }

    /** The learner's options of the properties, set by reflection (absent from older versions). */
    static LearnerConfig options(LearnerConfig config) throws ReflectiveOperationException {
        String weighting = System.getProperty("bench.weighting", "");
        String cap = System.getProperty("bench.cap", "");
        if (weighting.isEmpty() && cap.isEmpty()) {
            return config;
        }
        LearnerConfig.Builder b = config.toBuilder();
        if (!weighting.isEmpty()) {
            Class<?> kind = Class.forName("io.github.cnl.core.model.UpdateWeighting");
            Object value = kind.getField(weighting.equals("rows") ? "ROW_WEIGHTS" : "ARTIFICIAL_SITUATIONS").get(null);
            Method set = LearnerConfig.Builder.class.getMethod("updateWeighting", kind);
            set.invoke(b, value);
        }
        if (!cap.isEmpty()) {
            LearnerConfig.Builder.class.getMethod("neighborhoodCap", int.class).invoke(b, Integer.parseInt(cap));
        }
        return b.build();
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    }

    private static double[] round(double[] v) {
        double[] r = new double[v.length];
        for (int i = 0; i < v.length; i++) {
            r[i] = Math.round(v[i] * 1e4) / 1e4;
        }
        return r;
    }

    /** One learner on the arm task with its exploration stream. */
    private static final class Run {
        final InverseKinematicsTask task;
        final Exploration exploration;
        final ContextLearner learner;
        long seen;

        Run(int joints, int kn, long seed) throws ReflectiveOperationException {
            task = new InverseKinematicsTask(PlanarArm.equalSegments(joints, 50));
            exploration = new Exploration(joints, new SeededRandom(SeededRandom.derive(seed, joints, kn)));
            learner = new ContextLearner(options(LearnerConfig.builder().perceptions(task.perceptions())
                    .errorMargin(1).precisionRange(0.03).neighborhoodMultiplier(kn).seed(seed).build()));
        }

        void learnUntil(long count) {
            while (seen < count) {
                double[] posture = exploration.nextPosture();
                learner.learn(task.perceptions(posture), task.oracle(posture));
                seen++;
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
            long t0 = now();
            for (int k = 0; k < window; k++) {
                learner.learn(p[k], o[k]);
            }
            long t1 = now();
            seen += window;
            return (t1 - t0) / 1e9 / window;
        }
    }
}
