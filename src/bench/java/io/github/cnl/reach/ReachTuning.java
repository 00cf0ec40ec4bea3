package io.github.cnl.reach;

import io.github.cnl.bench.Stats;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.Point2;
import java.util.List;
import java.util.Locale;

/**
 * How the settings of the Jacobian exploitation were chosen (not a test): a grid of damping λ,
 * starts K, error scale r<sub>0</sub>, fit neighbours k, provider (stored samples, or the forward
 * model's contexts with a k_N and a pooling), on seeds the committed results do not use (default
 * base seed 1000); mean goal error in % of the diameter after each attempt (1 attempt: the open
 * loop, nothing learnt), mean ± standard error over episodes. With {@code -Dtune.census=true}
 * it prints instead, per arm and k_N, the fraction of the forward model's contexts whose model is
 * not constant after the training.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.reach.ReachTuning
 * -Dexec.classpathScope=test}; options (lists are comma-separated): {@code -Dtune.joints=2,3,6,10,20,30
 * -Dtune.episodes=3 -Dtune.seed=1000 -Dtune.goals=200 -Dtune.damping=3 -Dtune.candidates=3
 * -Dtune.errorScale=2.5 -Dtune.neighbours=16 -Dtune.provider=samples|contexts -Dtune.kn=0
 * -Dtune.pooling=CENTRES -Dtune.attempts=1}.
 */
public final class ReachTuning {

    private ReachTuning() {
    }

    /**
     * @param args unused; see the class comment for the properties
     */
    public static void main(String[] args) {
        int[] joints = Stats.ints(System.getProperty("tune.joints", "2,3,6,10,20,30"));
        int episodes = Integer.getInteger("tune.episodes", 3);
        long base = Long.getLong("tune.seed", 1000);
        int goals = Integer.getInteger("tune.goals", 200);
        if (Boolean.getBoolean("tune.census")) {
            census(joints, episodes, base, Stats.doubles(System.getProperty("tune.kn", "0,4,8")));
            return;
        }
        double[] dampings = Stats.doubles(System.getProperty("tune.damping", "3"));
        int[] candidates = Stats.ints(System.getProperty("tune.candidates", "3"));
        double[] scales = Stats.doubles(System.getProperty("tune.errorScale", "2.5"));
        int[] neighbors = Stats.ints(System.getProperty("tune.neighbours", "16"));
        String provider = System.getProperty("tune.provider", "samples");
        double kN = Double.parseDouble(System.getProperty("tune.kn", "0"));
        ContextJacobian.Pooling pooling = ContextJacobian.Pooling.valueOf(System.getProperty("tune.pooling", "CENTRES"));
        int attempts = Integer.getInteger("tune.attempts", 1);
        System.out.printf(Locale.ROOT, "provider %s%s, base seed %d, %d episodes, %d goals%n", provider,
                provider.equals("contexts") ? " k_N " + kN + " " + pooling : "", base, episodes, goals);
        for (int n : joints) {
            for (double lambda : dampings) {
                for (int k : candidates) {
                    for (double r0 : scales) {
                        for (int fit : neighbors) {
                            ReachSettings settings = ReachSettings.builder().damping(lambda).candidates(k).errorScale(r0)
                                    .attempts(attempts).build();
                            double[][] e = new double[attempts][episodes];
                            for (int x = 0; x < episodes; x++) {
                                ReachEpisode ex = new ReachEpisode(n, 1000, goals, ReachEpisode.seed(base, n, x));
                                double[] m = run(ex, settings, new FitSettings(fit, 0.5, 1e-3), provider, kN, pooling);
                                for (int a = 0; a < attempts; a++) {
                                    e[a][x] = m[a];
                                }
                            }
                            StringBuilder row = new StringBuilder(String.format(Locale.ROOT,
                                    "n=%2d lambda=%.2f K=%2d r0=%.2f k=%2d |", n, lambda, k, r0, fit));
                            for (int a = 0; a < attempts; a++) {
                                row.append(' ').append(a + 1).append(": ").append(Stats.percent(e[a]));
                            }
                            System.out.println(row);
                        }
                    }
                }
            }
        }
    }

    private static double[] run(ReachEpisode ex, ReachSettings settings, FitSettings fit, String provider, double kN,
            ContextJacobian.Pooling pooling) {
        int n = ex.arm.joints();
        SampleStore store = new SampleStore(n, 2);
        ForwardModel forward = provider.equals("contexts")
                ? new ForwardModel(n, 2, ForwardModel.Settings.defaults(ex.forwardSeed()).withNeighborhoodMultiplier(kN))
                : null;
        for (int i = 0; i < ex.data.size(); i++) {
            double[] p = ex.data.posture(i);
            double[] x = ex.arm.position(p);
            store.learn(p, x);
            if (forward != null) {
                forward.learn(p, x);
            }
        }
        JacobianProvider jacobians = forward != null ? new ContextJacobian(forward, fit, pooling)
                : new SampleJacobian(store, fit);
        JacobianExploitation open = new JacobianExploitation(store, jacobians, settings);
        double[] mean = new double[settings.attempts()];
        if (settings.attempts() == 1) {
            for (Point2 g : ex.goals) {
                mean[0] += GoalError.normalized(g, ex.arm.endEffector(open.solve(new double[] {g.x(), g.y()})),
                        ex.arm.reachableZone()) / ex.goals.size();
            }
            return mean;
        }
        ClosedLoop loop = new ClosedLoop(open, ex.arm::position, ReachableShell.of(ex.arm),
                forward == null ? List.of() : List.of(forward));
        for (Point2 g : ex.goals) {
            ReachResult r = loop.reach(new double[] {g.x(), g.y()});
            for (int a = 0; a < mean.length; a++) {
                mean[a] += r.errorAfter(a + 1) / ex.goals.size();
            }
        }
        return mean;
    }

    private static void census(int[] joints, int episodes, long base, double[] kns) {
        System.out.println("fraction of the forward model's contexts with a model that is not constant, after 1000 postures");
        for (int n : joints) {
            StringBuilder row = new StringBuilder(String.format(Locale.ROOT, "n=%2d", n));
            for (double kN : kns) {
                double[] f = new double[episodes];
                double contexts = 0;
                for (int x = 0; x < episodes; x++) {
                    ReachEpisode ex = new ReachEpisode(n, 1000, 1, ReachEpisode.seed(base, n, x));
                    ForwardModel m = new ForwardModel(n, 2,
                            ForwardModel.Settings.defaults(ex.forwardSeed()).withNeighborhoodMultiplier(kN));
                    for (int i = 0; i < ex.data.size(); i++) {
                        double[] p = ex.data.posture(i);
                        m.learn(p, ex.arm.position(p));
                    }
                    ContextCloud cloud = m.contexts();
                    f[x] = cloud.slopedCount() / (double) cloud.size();
                    contexts += cloud.size() / (double) episodes;
                }
                row.append(String.format(Locale.ROOT, " | k_N %.0f: %s %% sloped, %.0f contexts", kN, Stats.percent(f),
                        contexts));
            }
            System.out.println(row);
        }
    }
}
