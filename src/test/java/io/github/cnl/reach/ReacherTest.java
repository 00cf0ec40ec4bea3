package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.model.UpdateWeighting;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import org.junit.jupiter.api.Test;

class ReacherTest {

    private static final LearnerInverseModel.Parameters PAPER = new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 5);

    @Test
    void theJacobianSource_decidesWhichLearnersThereAre() {
        Reacher contexts = Reacher.builder(3, 2).inverseLearner(PAPER).build();
        assertInstanceOf(ContextJacobian.class, contexts.jacobians());
        assertTrue(contexts.forwardModel().isPresent());
        assertTrue(contexts.inverseLearner().isPresent());
        Reacher samples = Reacher.builder(3, 2).jacobians(Reacher.JacobianSource.SAMPLES).build();
        assertInstanceOf(SampleJacobian.class, samples.jacobians());
        assertFalse(samples.forwardModel().isPresent());
        assertFalse(samples.inverseLearner().isPresent());
    }

    @Test
    void learnerOptions_reachBothLearners_andTheDefaultChangesNothing() {
        Reacher capped = Reacher.builder(3, 2).inverseLearner(PAPER)
                .learnerOptions(c -> c.toBuilder().neighborhoodCap(6).updateWeighting(UpdateWeighting.ROW_WEIGHTS).build())
                .build();
        for (LearnerConfig c : new LearnerConfig[] {capped.forwardModel().orElseThrow().config(),
                capped.inverseLearner().orElseThrow().config()}) {
            assertEquals(6, c.neighborhoodCap());
            assertEquals(UpdateWeighting.ROW_WEIGHTS, c.updateWeighting());
        }
        Reacher plain = Reacher.builder(3, 2).inverseLearner(PAPER).build();
        assertEquals(new ForwardModel(3, 2, ForwardModel.Settings.defaults(0)).config(),
                plain.forwardModel().orElseThrow().config());
        assertEquals(new InverseLearner(3, 2, PAPER).config(), plain.inverseLearner().orElseThrow().config());
    }

    @Test
    void learnerOptions_thatChangeALearnersShapeOrGiveNothing_areRefused() {
        IllegalArgumentException shape = assertThrows(IllegalArgumentException.class, () -> Reacher.builder(3, 2)
                .learnerOptions(c -> c.toBuilder().perceptions(c.perceptions() + 1).build()).build());
        assertEquals("learner options must keep the learner's 3 perceptions and 2 outputs, got 4 and 2",
                shape.getMessage());
        IllegalArgumentException none = assertThrows(IllegalArgumentException.class,
                () -> Reacher.builder(3, 2).learnerOptions(c -> null).build());
        assertEquals("learner options gave no configuration", none.getMessage());
        assertThrows(NullPointerException.class, () -> Reacher.builder(3, 2).learnerOptions(null));
    }

    @Test
    void learn_feedsEveryPart_andABadSituationNone() {
        Reacher r = Reacher.builder(3, 2).inverseLearner(PAPER).build();
        r.learn(new double[] {0, 0.1, 0.2}, new double[] {49, 3});
        assertThrows(IllegalArgumentException.class, () -> r.learn(new double[] {0, 0.1, 0.2}, new double[] {49, Double.NaN}));
        assertThrows(IllegalArgumentException.class, () -> r.learn(new double[] {0, 0.1}, new double[] {49, 3}));
        assertEquals(1, r.store().size());
        assertEquals(1, r.forwardModel().orElseThrow().learningCycles());
        assertEquals(1, r.inverseLearner().orElseThrow().statistics().learningCycles());
    }

    @Test
    void badSettings_areRefused() {
        assertThrows(IllegalArgumentException.class, () -> Reacher.builder(0, 2));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> Reacher.builder(1, 2).inverseLearner(PAPER));
        assertTrue(e.getMessage().contains(">= 2 joints"), e.getMessage());
        assertThrows(NullPointerException.class, () -> Reacher.builder(2, 2).reach(null));
    }
}
