package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

/** A learner used by two threads at once says so instead of corrupting itself. */
class ConcurrentUseTest {

    private static ContextLearner learner() {
        return new ContextLearner(LearnerConfig.builder().perceptions(2).precisionRange(0.1).seed(5).build());
    }

    @Test
    void learnWhileAnotherThreadIsInsideLearn_isRefused_andLeavesTheLearnerUnchanged() throws Exception {
        ContextLearner learner = learner();
        CountDownLatch inside = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        learner.addListener(new LearnerListener() {
            @Override
            public void onCycleEnd(long cycle) {
                inside.countDown();
                try {
                    release.await(30, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        });
        Thread other = new Thread(() -> learner.learn(new double[] {0.2, 0.3}, 1));
        other.start();
        assertTrue(inside.await(30, TimeUnit.SECONDS));
        try {
            IllegalStateException e = assertThrows(IllegalStateException.class,
                    () -> learner.learn(new double[] {0.8, 0.9}, 2));
            assertTrue(e.getMessage().contains("another thread"), e.getMessage());
            assertThrows(IllegalStateException.class, () -> learner.predict(new double[] {0.2, 0.3}));
            assertThrows(IllegalStateException.class, () -> learner.exploit(new int[] {0}, new double[] {0.2}));
        } finally {
            release.countDown();
            other.join();
        }
        assertEquals(1, learner.statistics().learningCycles());
        assertEquals(1, learner.statistics().contextsAlive());
        learner.learn(new double[] {0.8, 0.9}, 2);
        assertEquals(2, learner.statistics().learningCycles());
    }

    @Test
    void twoThreadsHammeringLearn_neverCorruptIt() throws Exception {
        ContextLearner learner = learner();
        AtomicInteger accepted = new AtomicInteger();
        Runnable work = () -> {
            SeededRandom r = new SeededRandom(Thread.currentThread().getId());
            for (int t = 0; t < 20_000; t++) {
                double a = r.nextDouble();
                double b = r.nextDouble();
                try {
                    learner.learn(new double[] {a, b}, a * b * 10);
                    accepted.incrementAndGet();
                } catch (IllegalStateException e) {
                    assertTrue(e.getMessage().contains("another thread"), e.getMessage());
                }
            }
        };
        Thread one = new Thread(work);
        Thread two = new Thread(work);
        one.start();
        two.start();
        one.join();
        two.join();
        LearnerStatistics s = learner.statistics();
        assertEquals(accepted.get(), s.learningCycles());
        assertEquals(s.contextsAlive(), s.contextsCreated() - s.contextsDestroyed());
        Set<Long> ids = new HashSet<>();
        for (ContextSnapshot c : learner.snapshot().contexts()) {
            assertTrue(ids.add(c.id()), "duplicate id " + c.id());
        }
        ContextLearner copy = ContextLearner.fromState(learner.exportState());
        assertEquals(learner.snapshot(), copy.snapshot());
    }
}
