package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import org.junit.jupiter.api.Test;

class TaskLearnerTest {

    private static final LearnerConfig CONFIG = LearnerConfig.builder().perceptions(2).neighborhoodMultiplier(2)
            .seed(5).build();

    @Test
    void oneOutput_isExactlyTheConfiguredLearner() {
        TaskLearner t = new TaskLearner(CONFIG, 1);
        ContextLearner plain = new ContextLearner(CONFIG);
        SeededRandom rng = new SeededRandom(3);
        for (int i = 0; i < 300; i++) {
            double[] p = {rng.nextDouble() * 10, rng.nextDouble() * 10};
            double o = p[0] * p[1];
            t.learn(p, new double[] {o});
            plain.learn(p, o);
        }
        assertEquals(plain.statistics(), t.statistics());
        Exploitation e = plain.exploit(new int[] {1}, new double[] {4.5});
        Answer a = t.answer(new Query(new int[] {1}, new double[] {4.5}));
        assertArrayEquals(e.perceptions(), a.perceptions());
        assertArrayEquals(new double[] {e.prediction()}, a.outputs());
        assertArrayEquals(new double[] {plain.predict(new double[] {1, 2})}, t.predict(new double[] {1, 2}));
    }

    @Test
    void severalOutputs_oneLearnerOfMOutputs_answersFromOneContext() {
        TaskLearner t = new TaskLearner(CONFIG, 3);
        assertEquals(3, t.outputs());
        assertEquals(2, t.perceptions());
        assertEquals(3, t.learner().outputs());
        assertEquals(CONFIG.seed(), t.learner().config().seed());
        assertArrayEquals(new double[] {1, 1, 1}, t.learner().config().errorMargins(), "the one margin for all");
        ContextLearner plain = new ContextLearner(CONFIG.toBuilder().outputs(3).build());
        SeededRandom rng = new SeededRandom(4);
        for (int i = 0; i < 200; i++) {
            double[] p = {rng.nextDouble(), rng.nextDouble()};
            double[] o = {p[0], p[1], p[0] + p[1]};
            t.learn(p, o);
            plain.learn(p, o);
        }
        assertEquals(plain.statistics(), t.statistics());
        assertEquals(200, t.statistics().learningCycles());
        Answer a = t.answer(new Query(new int[] {0}, new double[] {0.3}));
        Exploitation e = plain.exploit(new int[] {0}, new double[] {0.3});
        assertArrayEquals(e.perceptions(), a.perceptions());
        assertArrayEquals(e.predictions(), a.outputs());
        assertArrayEquals(plain.predictAll(new double[] {0.2, 0.7}), t.predict(new double[] {0.2, 0.7}));
    }

    @Test
    void wrapsAnExistingLearner_andRefusesAConfigOfOtherOutputs() {
        ContextLearner two = new ContextLearner(CONFIG.toBuilder().outputs(2).errorMargins(0.5, 2).build());
        assertSame(two, TaskLearner.of(two).learner());
        assertEquals(2, new TaskLearner(two.config(), 2).outputs());
        assertArrayEquals(new double[] {0.5, 2}, new TaskLearner(two.config(), 2).learner().config().errorMargins());
        assertEquals("config has 2 outputs, but the task has 3",
                assertThrows(IllegalArgumentException.class, () -> new TaskLearner(two.config(), 3)).getMessage());
    }

    @Test
    void malformedInput_isRefused_andNothingIsLearnt() {
        TaskLearner t = new TaskLearner(CONFIG, 2);
        assertEquals("expected 2 outputs, got 1",
                assertThrows(IllegalArgumentException.class, () -> t.learn(new double[] {1, 2}, new double[] {1}))
                        .getMessage());
        assertEquals("output 1 must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {1, 2}, new double[] {1, Double.NaN})).getMessage());
        assertEquals("perception 0 must be finite, got Infinity", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {Double.POSITIVE_INFINITY, 2}, new double[] {1, 1})).getMessage());
        assertEquals("expected 2 perceptions, got 3", assertThrows(IllegalArgumentException.class,
                () -> t.learn(new double[] {1, 2, 3}, new double[] {1, 1})).getMessage());
        assertEquals(0, t.statistics().learningCycles());
        assertThrows(IllegalStateException.class, () -> t.predict(new double[] {1, 2}));
        assertEquals("outputs must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new TaskLearner(CONFIG, 0)).getMessage());
    }
}
