package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import org.junit.jupiter.api.Test;

class InverseLearnerTest {

    @Test
    void inThePlane_isThePapersInverseModel() {
        long seed = 51;
        LearnerInverseModel.Parameters parameters = new LearnerInverseModel.Parameters(0.03, 6, 1, 0.1,
                LearnerInverseModel.learnerSeed(seed));
        PlanarArm arm = PlanarArm.equalSegments(3);
        LearnerInverseModel paper = new LearnerInverseModel("learner", arm, parameters);
        InverseLearner mine = new InverseLearner(3, 2, parameters);
        assertEquals(paper.config(), mine.config());
        paper.train(TrainingSet.forEpisode(arm, 300, seed));
        Arms.train(mine, arm, 300, seed);
        for (double[] g : Arms.goals(arm, 30, 1, 52)) {
            assertArrayEquals(paper.solve(new Point2(g[0], g[1])), mine.solve(g));
        }
        assertEquals(300, mine.statistics().learningCycles());
    }

    @Test
    void badInput_isRefused() {
        LearnerInverseModel.Parameters parameters = new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 0);
        assertThrows(IllegalArgumentException.class, () -> new InverseLearner(1, 2, parameters));
        InverseLearner l = new InverseLearner(3, 2, parameters);
        assertThrows(IllegalStateException.class, () -> l.solve(new double[] {1, 1}));
        assertThrows(IllegalArgumentException.class, () -> l.learn(new double[] {0, 0, 0}, new double[] {1, 1, 1}));
        assertEquals(0, l.statistics().learningCycles());
    }
}
