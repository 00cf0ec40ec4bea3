package io.github.cnl.reach;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.VectorSource;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.KinematicChain;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * A hand-run study (not a test) of the chain's structure that {@link ChainJacobian} fits once over
 * the stored situations, on random serial chains (none of them a bundled robot):
 * for each chain, how often the structure of the whole chain is found (a Jacobian of support 0),
 * how far its Jacobians are from the exact ones at fresh postures (the largest relative error over
 * 50), and how long the first Jacobian takes (the fit, cold for the first chain). Chains have
 * {@code chains.joints} joints (a list: one round per count), random offsets of 0.02 to
 * 0.4 m, random frame rotations, axes along x, y or z of their frame, limits of ±1 to ±3.1 rad;
 * {@code chains.sliding} of the joints, at random places, are prismatic instead (travel of 0.2 to
 * 0.6 m); the stored positions carry Gaussian noise of {@code chains.noise} metres on each coordinate.
 *
 * <p>Run with {@code mvn -o -q -B test-compile exec:java -Dexec.mainClass=io.github.cnl.reach.ChainStructureStudy
 * -Dexec.classpathScope=test}; options: {@code -Dchains.count=30 -Dchains.joints=6,7
 * -Dchains.postures=1000,3000 -Dchains.seed=1 -Dchains.noise=0 -Dchains.sliding=0}.
 */
public final class ChainStructureStudy {

    private static final double NOISE = Double.parseDouble(System.getProperty("chains.noise", "0"));
    private static final int SLIDING = Integer.getInteger("chains.sliding", 0);

    private ChainStructureStudy() {
    }

    /** @param args unused; see the class comment for the properties */
    public static void main(String[] args) {
        int count = Integer.getInteger("chains.count", 30);
        long seed = Long.getLong("chains.seed", 1);
        for (String joints : System.getProperty("chains.joints", "6,7").split(",")) {
            for (String postures : System.getProperty("chains.postures", "1000,3000").split(",")) {
                run(count, Integer.parseInt(joints), Integer.parseInt(postures), seed);
            }
        }
    }

    private static void run(int count, int joints, int postures, long seed) {
        int found = 0;
        double[] worst = new double[count];
        double[] millis = new double[count];
        for (int c = 0; c < count; c++) {
            ChainTask task = ChainTask.fromUrdf(randomChain(new Random(seed * 1_000_003L + 31L * joints + c), joints),
                    null);
            KinematicChain chain = task.chain();
            SampleStore store = new SampleStore(joints, 3);
            VectorSource babble = task.exploration(new SeededRandom(SeededRandom.derive(seed, c)));
            Random noise = new Random(SeededRandom.derive(seed, 2000 + c));
            for (int i = 0; i < postures; i++) {
                double[] q = babble.next();
                double[] x = chain.position(q);
                for (int k = 0; k < 3; k++) {
                    x[k] += NOISE * noise.nextGaussian();
                }
                store.learn(q, x);
            }
            ChainJacobian provider = new ChainJacobian(store, FitSettings.SAMPLES_DEFAULT);
            VectorSource fresh = task.exploration(new SeededRandom(SeededRandom.derive(seed, 1000 + c)));
            long t0 = System.nanoTime();
            LocalJacobian first = provider.at(fresh.next());
            millis[c] = (System.nanoTime() - t0) / 1e6;
            if (first.support() == 0) {
                found++;
            }
            for (int t = 0; t < 50; t++) {
                double[] q = fresh.next();
                worst[c] = Math.max(worst[c], relative(provider.at(q).matrix(), chain.jacobian(q)));
            }
        }
        Arrays.sort(worst);
        Arrays.sort(millis);
        System.out.printf(Locale.ROOT, "%d random chains of %d joints (%d sliding), %d postures, noise %.1e m: whole structure found on %d;"
                + " worst relative Jacobian error per chain: median %.1e, max %.1e; first Jacobian median %.0f ms,"
                + " max %.0f ms%n", count, joints, SLIDING, postures, NOISE, found, worst[count / 2], worst[count - 1],
                millis[count / 2], millis[count - 1]);
    }

    private static String randomChain(Random r, int joints) {
        StringBuilder s = new StringBuilder("<robot name=\"random\">\n");
        for (int i = 0; i <= joints + 1; i++) {
            s.append("  <link name=\"l").append(i).append("\"/>\n");
        }
        String[] axes = {"1 0 0", "0 1 0", "0 0 1"};
        boolean[] slides = new boolean[joints];
        for (int k = 0; k < Math.min(SLIDING, joints); k++) {
            int j = r.nextInt(joints);
            while (slides[j]) {
                j = (j + 1) % joints;
            }
            slides[j] = true;
        }
        for (int i = 0; i <= joints; i++) {
            double length = 0.02 + 0.38 * r.nextDouble();
            String xyz = String.format(Locale.ROOT, "%.4f %.4f %.4f", 0.3 * length * (r.nextDouble() - 0.5),
                    0.3 * length * (r.nextDouble() - 0.5), length);
            if (i == joints) {
                s.append(String.format(Locale.ROOT, "  <joint name=\"tip\" type=\"fixed\"><parent link=\"l%d\"/>"
                        + "<child link=\"l%d\"/><origin xyz=\"%s\"/></joint>%n", i, i + 1, xyz));
                break;
            }
            String rpy = String.format(Locale.ROOT, "%.4f %.4f %.4f", 0.8 * (r.nextDouble() - 0.5),
                    0.8 * (r.nextDouble() - 0.5), 0.8 * (r.nextDouble() - 0.5));
            double lower = slides[i] ? -0.1 - 0.2 * r.nextDouble() : -(1 + 2.1 * r.nextDouble());
            double upper = slides[i] ? 0.1 + 0.2 * r.nextDouble() : 1 + 2.1 * r.nextDouble();
            s.append(String.format(Locale.ROOT, "  <joint name=\"j%d\" type=\"%s\"><parent link=\"l%d\"/>"
                    + "<child link=\"l%d\"/><origin xyz=\"%s\" rpy=\"%s\"/><axis xyz=\"%s\"/>"
                    + "<limit lower=\"%.3f\" upper=\"%.3f\" effort=\"1\" velocity=\"1\"/></joint>%n", i,
                    slides[i] ? "prismatic" : "revolute", i, i + 1, xyz,
                    rpy, axes[r.nextInt(3)], lower, upper));
        }
        return s.append("</robot>\n").toString();
    }

    private static double relative(double[][] a, double[][] exact) {
        double e = 0;
        double t = 0;
        for (int i = 0; i < exact.length; i++) {
            for (int j = 0; j < exact[i].length; j++) {
                e += (a[i][j] - exact[i][j]) * (a[i][j] - exact[i][j]);
                t += exact[i][j] * exact[i][j];
            }
        }
        return Math.sqrt(e / t);
    }
}
