package io.github.cnl.tasks.reach;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.arm.Exploration;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;

/** Shared set-ups of the reaching tests: training situations and goals of the paper's planar arms. */
final class Arms {

    private Arms() {
    }

    /**
     * Feeds a learner the first {@code size} postures of the experience with seed {@code seed}
     * ({@link TrainingSet#forExperience}) and the positions the arm reaches with them.
     */
    static void train(ObservationLearner learner, PlanarArm arm, int size, long seed) {
        TrainingSet data = TrainingSet.forExperience(arm, size, seed);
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
}
