package io.github.cnl.reach;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.SpatialArm;
import io.github.cnl.tasks.arm.SpatialReach;
import io.github.cnl.tasks.arm.TrainingSet;

/** Shared set-ups of the reaching tests: training situations and goals of the planar and spatial arms. */
final class Arms {

    private Arms() {
    }

    /**
     * Feeds a learner the first {@code size} postures of the episode with seed {@code seed}
     * ({@link TrainingSet#forEpisode}) and the positions the arm reaches with them.
     */
    static void train(ObservationLearner learner, PlanarArm arm, int size, long seed) {
        TrainingSet data = TrainingSet.forEpisode(arm, size, seed);
        for (int i = 0; i < data.size(); i++) {
            double[] p = data.posture(i);
            learner.learn(p, arm.position(p));
        }
    }

    /** Postures drawn by the paper's exploration on a given seed. */
    static double[][] postures(int joints, int count, long seed) {
        Exploration e = new Exploration(joints, new SeededRandom(seed));
        double[][] p = new double[count][];
        for (int i = 0; i < count; i++) {
            p[i] = e.nextPosture();
        }
        return p;
    }

    /** Goals uniform over the area of a disk of {@code fraction} of the arm's reach. */
    static double[][] goals(PlanarArm arm, int count, double fraction, long seed) {
        SeededRandom rng = new SeededRandom(seed);
        double[][] g = new double[count][];
        for (int i = 0; i < count; i++) {
            Point2 p = arm.reachableZone().sample(GoalSampling.AREA, rng);
            g[i] = new double[] {fraction * p.x(), fraction * p.y()};
        }
        return g;
    }

    /** Feeds a learner {@code size} postures of the paper's exploration on a seed and where the spatial arm puts them. */
    static void train(ObservationLearner learner, SpatialArm arm, int size, long seed) {
        for (double[] p : postures(arm.joints(), size, seed)) {
            learner.learn(p, arm.position(p));
        }
    }

    /**
     * Goals uniform in the volume a spatial arm reaches, kept only when at least {@code margin} (a
     * fraction of the arm's length) inside its border.
     */
    static double[][] goals(SpatialArm arm, int count, double margin, long seed) {
        SpatialReach reach = SpatialReach.of(arm);
        double l = arm.totalLength() / arm.joints();
        double r = reach.maxHeight();
        double m = margin * arm.totalLength();
        SeededRandom rng = new SeededRandom(seed);
        double[][] g = new double[count][];
        int i = 0;
        while (i < count) {
            double[] p = reach.sample(rng);
            double rho = Math.hypot(p[0], p[1]);
            boolean inside = Math.hypot(rho - l, p[2]) <= r - m && (arm.joints() > 3 || Math.hypot(rho + l, p[2]) >= r + m);
            if (inside) {
                g[i++] = p;
            }
        }
        return g;
    }
}
