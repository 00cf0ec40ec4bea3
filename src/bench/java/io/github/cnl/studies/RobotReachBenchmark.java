package io.github.cnl.studies;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ForwardModel;
import io.github.cnl.reach.ReachResult;
import io.github.cnl.reach.ReachSettings;
import io.github.cnl.reach.ReachableShell;
import io.github.cnl.reach.Reacher;
import io.github.cnl.reach.TestChains;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.JointLimits;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import io.github.cnl.tasks.chain.SolveRates;
import java.util.List;
import java.util.Locale;

/**
 * A plain benchmark harness (not a test), one thread, on the bundled robots (and the tests' own,
 * {@link TestChains}, by name): the forward kinematics'
 * time per posture, the exact-model damped least squares within the joint limits
 * ({@link KinematicDampedLeastSquares}, started from the stored posture whose tip is nearest to the
 * goal), and the closed loop of learnt Jacobians within the limits from N stored postures (the share
 * of goals within 1 mm after 5, 10 and 20 executions). Postures are drawn uniformly within the limits,
 * goals are the tips of fresh postures drawn the same way. The open loop's time per goal is measured
 * on goals of their own, before the closed loop learns anything, over 3 rounds after one untimed
 * round of the same goals (the JIT's warm-up); the first answer's time is printed apart (with
 * {@code chain} Jacobians it includes the fit of the whole chain's structure, cold); the closed loop's includes its
 * learning of every execution and stops at a goal once a landing is within 10 µm.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java
 * -Dexec.mainClass=io.github.cnl.studies.RobotReachBenchmark -Dexec.classpathScope=test}; options:
 * {@code -Drobots.names=iiwa14,panda,ur5e -Drobots.parts=fk,dls,loop -Drobots.postures=3000
 * -Drobots.goals=1000 -Drobots.loopGoals=200 -Drobots.seed=0 -Drobots.provider=chain|samples|contexts
 * -Drobots.damping=0.1 -Drobots.errorScale=2.5 -Drobots.candidates=3 (lists of dampings and error scales are swept) -Drobots.margin=0.01 -Drobots.seconds=60} (the closed
 * loop stops at the first goal past that many seconds per robot) {@code -Drobots.noise=0} (Gaussian
 * noise, metres, on every observed position, babbled or executed: the true errors of the open loop
 * and of the closed loop's final posture are then printed too).
 */
public final class RobotReachBenchmark {

    private RobotReachBenchmark() {
    }

    /** @param args unused; see the class comment for the properties */
    public static void main(String[] args) {
        List<String> names = List.of(System.getProperty("robots.names", "iiwa14,panda,ur5e").split(","));
        List<String> parts = List.of(System.getProperty("robots.parts", "fk,dls,loop").split(","));
        for (String name : names) {
            ChainTask task = TestChains.NAMES.contains(name) ? TestChains.task(name) : ChainTask.bundled(name, null);
            if (parts.contains("fk")) {
                forwardKinematics(task);
            }
            if (parts.contains("dls")) {
                dampedLeastSquares(task);
            }
            if (parts.contains("loop")) {
                for (String damping : System.getProperty("robots.damping", "0.1").split(",")) {
                    for (String scale : System.getProperty("robots.errorScale", "2.5").split(",")) {
                        closedLoop(task, Double.parseDouble(damping), Double.parseDouble(scale));
                    }
                }
            }
        }
    }

    private static void forwardKinematics(ChainTask task) {
        KinematicChain chain = task.chain();
        VectorSource source = task.exploration(new SeededRandom(1));
        double[][] postures = new double[4096][];
        for (int i = 0; i < postures.length; i++) {
            postures[i] = source.next();
        }
        double sink = 0;
        for (int r = 0; r < 200; r++) {
            for (double[] q : postures) {
                sink += chain.position(q)[0];
            }
        }
        int rounds = 500;
        long t0 = System.nanoTime();
        for (int r = 0; r < rounds; r++) {
            for (double[] q : postures) {
                sink += chain.position(q)[0];
            }
        }
        long t1 = System.nanoTime();
        for (int r = 0; r < rounds / 5; r++) {
            for (double[] q : postures) {
                sink += chain.jacobian(q)[0][0];
            }
        }
        long t2 = System.nanoTime();
        System.out.printf(Locale.ROOT, "%s: forward kinematics %.3f us per posture, Jacobian %.3f us (%s)%n",
                chain.robot(), (t1 - t0) / 1e3 / rounds / postures.length,
                (t2 - t1) / 1e3 / (rounds / 5) / postures.length, sink == 0 ? "-" : "ok");
    }

    private static double[][][] babble(ChainTask task, int count, long seed) {
        VectorSource source = task.exploration(new SeededRandom(SeededRandom.derive(seed, 1)));
        double[][] postures = new double[count][];
        double[][] tips = new double[count][];
        for (int i = 0; i < count; i++) {
            postures[i] = source.next();
            tips[i] = task.chain().position(postures[i]);
        }
        return new double[][][] {postures, tips};
    }

    private static void dampedLeastSquares(ChainTask task) {
        KinematicChain chain = task.chain();
        int count = Integer.getInteger("robots.postures", 3000);
        int goals = Integer.getInteger("robots.goals", 1000);
        long seed = Long.getLong("robots.seed", 0);
        double[][][] data = babble(task, count, seed);
        KinematicDampedLeastSquares dls = new KinematicDampedLeastSquares(chain, 2 * chain.totalLength());
        JointLimits limits = chain.jointLimits();
        for (int warm = 0; warm < 2; warm++) {
            VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, 2 + warm)));
            double[] errors = new double[goals];
            boolean inside = true;
            long t0 = System.nanoTime();
            for (int g = 0; g < goals; g++) {
                double[] goal = goalSource.next();
                double[] q = dls.solve(data[0][nearest(data[1], goal)], goal);
                inside &= limits.contains(q);
                errors[g] = KinematicDampedLeastSquares.distance(goal, chain.position(q));
            }
            long t1 = System.nanoTime();
            if (warm == 1) {
                SolveRates rates = SolveRates.of(errors);
                System.out.printf(Locale.ROOT, "%s: exact-model DLS from %d postures, %d goals: %.1f %% within 10 um,"
                        + " %.1f %% within 1 mm, median %.2e m, p95 %.2e m, %.1f us per goal (nearest start"
                        + " included), all within limits: %s%n", chain.robot(), count, goals,
                        100 * share(errors, 1e-5), 100 * rates.solved1mm(), rates.medianErrorM(), rates.p95ErrorM(),
                        (t1 - t0) / 1e3 / goals, inside);
            }
        }
    }

    private static void closedLoop(ChainTask task, double damping, double errorScale) {
        KinematicChain chain = task.chain();
        int count = Integer.getInteger("robots.postures", 3000);
        int goals = Integer.getInteger("robots.loopGoals", 200);
        long seed = Long.getLong("robots.seed", 0);
        double seconds = Double.parseDouble(System.getProperty("robots.seconds", "60"));
        String provider = System.getProperty("robots.provider", "chain");
        double diameter = 2 * chain.totalLength();
        ReachSettings settings = ReachSettings.builder()
                .damping(damping).errorScale(errorScale)
                .candidates(Integer.getInteger("robots.candidates", 3)).attempts(20).tolerance(1e-5 / diameter).build();
        Reacher.Builder b = Reacher.builder(chain.joints(), 3).reach(settings).limits(chain.jointLimits());
        if (provider.equals("samples")) {
            b.jacobians(Reacher.JacobianSource.SAMPLES);
        } else if (provider.equals("chain")) {
            b.jacobians(Reacher.JacobianSource.CHAIN);
        } else {
            double margin = Double.parseDouble(System.getProperty("robots.margin", "0.01"));
            b.forwardModel(new ForwardModel.Settings(0.03, 0, margin, AngleUnit.RADIAN, seed));
        }
        Reacher reacher = b.build();
        double[][][] data = babble(task, count, seed);
        double noise = Double.parseDouble(System.getProperty("robots.noise", "0"));
        java.util.Random sensor = new java.util.Random(SeededRandom.derive(seed, 9));
        long l0 = System.nanoTime();
        for (int i = 0; i < count; i++) {
            reacher.learn(data[0][i], observed(data[1][i], noise, sensor));
        }
        long l1 = System.nanoTime();
        JointLimits limits = chain.jointLimits();
        boolean[] inside = {true};
        ClosedLoop loop = reacher.closedLoop(q -> {
            inside[0] &= limits.contains(q);
            return observed(chain.position(q), noise, sensor);
        }, new ReachableShell(3, 0, chain.totalLength()));
        VectorSource openGoals = task.goals(new SeededRandom(SeededRandom.derive(seed, 3)));
        double[][] open = new double[goals][];
        for (int g = 0; g < goals; g++) {
            open[g] = openGoals.next();
        }
        long f0 = System.nanoTime();
        double openSink = reacher.openLoop().solve(open[0])[0];
        long f1 = System.nanoTime();
        for (double[] goal : open) {
            openSink += reacher.openLoop().solve(goal)[0];
        }
        long o0 = System.nanoTime();
        for (int round = 0; round < 3; round++) {
            for (double[] goal : open) {
                openSink += reacher.openLoop().solve(goal)[0];
            }
        }
        long o1 = System.nanoTime();
        VectorSource goalSource = task.goals(new SeededRandom(SeededRandom.derive(seed, 2)));
        int[] ks = {1, 2, 3, 5, 10, 20};
        double[][] after = new double[ks.length][goals];
        double[] trueFinal = new double[goals];
        double[] trueOpen = new double[goals];
        int done = 0;
        long t0 = System.nanoTime();
        for (int g = 0; g < goals && (System.nanoTime() - t0) / 1e9 < seconds; g++) {
            double[] goal = goalSource.next();
            if (noise > 0) {
                trueOpen[g] = distance(goal, chain.position(reacher.openLoop().solve(goal)));
            }
            ReachResult r = loop.reach(goal);
            double[] e = r.errors();
            for (int k = 0; k < ks.length; k++) {
                after[k][g] = e[ks[k] - 1] * diameter;
            }
            trueFinal[g] = distance(goal, chain.position(r.posture()));
            done++;
        }
        long t1 = System.nanoTime();
        StringBuilder s = new StringBuilder();
        for (int k = 0; k < ks.length; k++) {
            double[] errs = java.util.Arrays.copyOf(after[k], done);
            SolveRates rates = SolveRates.of(errs);
            s.append(String.format(Locale.ROOT, " k=%d: %.1f %% / %.1f %% (median %.1e m)", ks[k],
                    100 * rates.solved1mm(), 100 * rates.solved5mm(), rates.medianErrorM()));
        }
        System.out.printf(Locale.ROOT, "%s: closed loop (%s Jacobians, lambda %.3g, r0 %.3g, K %d) from %d postures, %d goals,"
                + " within 1 mm / 5 mm after k executions:%s; learning %.1f s, first answer %.1f ms, open loop %.3f ms per goal (%s),"
                + " closed loop %.2f ms per goal, all within limits: %s%n",
                chain.robot(), provider, settings.damping(), settings.errorScale(), settings.candidates(), count, done, s,
                (l1 - l0) / 1e9, (f1 - f0) / 1e6, (o1 - o0) / 1e6 / (3.0 * goals), Double.isFinite(openSink) ? "ok" : "-",
                (t1 - t0) / 1e6 / done, inside[0]);
        if (noise > 0) {
            SolveRates open1 = SolveRates.of(java.util.Arrays.copyOf(trueOpen, done));
            SolveRates last = SolveRates.of(java.util.Arrays.copyOf(trueFinal, done));
            System.out.printf(Locale.ROOT, "%s: with %.1e m of noise on every observed position, the true errors:"
                    + " open loop %.1f %% / %.1f %% within 1 mm / 5 mm (median %.1e m), the closed loop's best"
                    + " observed posture after 20 executions %.1f %% / %.1f %% (median %.1e m)%n", chain.robot(), noise,
                    100 * open1.solved1mm(), 100 * open1.solved5mm(), open1.medianErrorM(), 100 * last.solved1mm(),
                    100 * last.solved5mm(), last.medianErrorM());
        }
    }

    private static double[] observed(double[] position, double noise, java.util.Random sensor) {
        if (noise > 0) {
            for (int c = 0; c < position.length; c++) {
                position[c] += noise * sensor.nextGaussian();
            }
        }
        return position;
    }

    private static double distance(double[] a, double[] b) {
        double s = 0;
        for (int c = 0; c < a.length; c++) {
            s += (a[c] - b[c]) * (a[c] - b[c]);
        }
        return Math.sqrt(s);
    }

    private static double share(double[] errors, double within) {
        int c = 0;
        for (double e : errors) {
            if (e <= within) {
                c++;
            }
        }
        return (double) c / errors.length;
    }

    private static int nearest(double[][] tips, double[] goal) {
        int best = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int i = 0; i < tips.length; i++) {
            double dx = tips[i][0] - goal[0];
            double dy = tips[i][1] - goal[1];
            double dz = tips[i][2] - goal[2];
            double d = dx * dx + dy * dy + dz * dz;
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }
}
