package io.github.cnl.reach;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test), one thread: the open loop's time per goal on a robot's
 * chain within its joint limits, from N postures drawn uniformly within the limits, with the
 * nearest situations and contexts searched through the indexes (the default) and through plain
 * linear scans, in one JVM, rounds of the two alternating after a common warm-up; it checks that
 * both give the same postures. Reported: the median over the rounds of each, as wall time and as
 * the thread's CPU time (which a machine shared with other work inflates less), and their ratio.
 * Goals are the tips of fresh postures; nothing is learnt between them.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java
 * -Dexec.mainClass=io.github.cnl.reach.OpenLoopSpeedBenchmark -Dexec.classpathScope=test}; options:
 * {@code -Dspeed.names=iiwa14,panda,ur5e -Dspeed.providers=samples,contexts -Dspeed.postures=3000
 * -Dspeed.goals=200 -Dspeed.rounds=10 -Dspeed.seed=0} (bundled robots or {@link TestChains}' names).
 */
public final class OpenLoopSpeedBenchmark {

    private OpenLoopSpeedBenchmark() {
    }

    /** @param args unused; see the class comment for the properties */
    public static void main(String[] args) {
        List<String> names = List.of(System.getProperty("speed.names", "iiwa14,panda,ur5e").split(","));
        List<String> providers = List.of(System.getProperty("speed.providers", "samples,contexts").split(","));
        int count = Integer.getInteger("speed.postures", 3000);
        int goals = Integer.getInteger("speed.goals", 200);
        int rounds = Integer.getInteger("speed.rounds", 10);
        long seed = Long.getLong("speed.seed", 0);
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        for (String name : names) {
            ChainTask task = TestChains.NAMES.contains(name) ? TestChains.task(name) : ChainTask.bundled(name, null);
            int n = task.chain().joints();
            for (String provider : providers) {
                Reacher reacher = Reacher.builder(n, 3)
                        .jacobians(provider.equals("samples") ? Reacher.JacobianSource.SAMPLES
                                : Reacher.JacobianSource.CONTEXTS)
                        .reach(ReachSettings.builder().damping(0.1).errorScale(2.5).candidates(3).build())
                        .limits(task.chain().jointLimits()).build();
                VectorSource postures = task.exploration(new SeededRandom(SeededRandom.derive(seed, 1)));
                for (int i = 0; i < count; i++) {
                    double[] q = postures.next();
                    reacher.learn(q, task.chain().position(q));
                }
                VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, 3)));
                double[][] goal = new double[goals][];
                for (int g = 0; g < goals; g++) {
                    goal[g] = goalSource.next();
                }
                double[][][] answers = new double[2][goals][];
                double[][] wall = new double[2][rounds];
                double[][] cpu = new double[2][rounds];
                for (int round = -2; round < 2 * rounds; round++) {
                    int mode = Math.floorMod(round, 2);
                    reacher.useIndex(mode == 0);
                    long w0 = System.nanoTime();
                    long c0 = threads.getCurrentThreadCpuTime();
                    for (int g = 0; g < goals; g++) {
                        answers[mode][g] = reacher.openLoop().solve(goal[g]);
                    }
                    long c1 = threads.getCurrentThreadCpuTime();
                    long w1 = System.nanoTime();
                    if (round >= 0) {
                        wall[mode][round / 2] = (w1 - w0) / 1e6 / goals;
                        cpu[mode][round / 2] = (c1 - c0) / 1e6 / goals;
                    }
                }
                boolean same = Arrays.deepEquals(answers[0], answers[1]);
                System.out.printf(Locale.ROOT, "%s, %s Jacobians, %d postures, %d goals: open loop per goal, median of %d"
                        + " rounds: indexes %.3f ms (CPU %.3f ms), scans %.3f ms (CPU %.3f ms); scans / indexes %.2f (CPU %.2f);"
                        + " same postures: %s%n", task.chain().robot(), provider, count, goals, rounds, median(wall[0]),
                        median(cpu[0]), median(wall[1]), median(cpu[1]), median(wall[1]) / median(wall[0]),
                        median(cpu[1]) / median(cpu[0]), same);
            }
        }
    }

    private static double median(double[] values) {
        double[] s = values.clone();
        Arrays.sort(s);
        return s.length % 2 == 1 ? s[s.length / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
    }
}
