package io.github.cnl.example;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;

/** Learns f(x, y) = x + 2y from 3000 random situations, then predicts it and completes a partial input. */
public final class QuickStart {

    private QuickStart() {
    }

    /** @param args none */
    public static void main(String[] args) {
        LearnerConfig config = LearnerConfig.builder()
                .perceptions(2)               // n: the learner sees (x, y)
                .errorMargin(0.05)            // ε: a prediction within 0.05 is good
                .precisionRange(0.05)         // ρ: a new context reaches 5 % of each range either side
                .neighborhoodMultiplier(4)    // k_N: cooperate with neighbours within 4 creation radii
                .seed(42)                     // the only source of randomness
                .build();
        ContextLearner learner = new ContextLearner(config);

        SeededRandom random = new SeededRandom(7);
        for (int k = 0; k < 3000; k++) {
            double x = random.nextDouble();
            double y = random.nextDouble();
            learner.learn(new double[] {x, y}, x + 2 * y);           // one exogenous learning situation
        }

        double z = learner.predict(new double[] {0.3, 0.6});           // about 0.3 + 2 * 0.6 = 1.5
        Exploitation e = learner.exploit(new int[] {0}, new double[] {0.3}); // only x is given:
        double yGuess = e.perception(1);                                  // y from the answering context
        System.out.printf("f(0.3, 0.6) = %.3f; with x = 0.3 alone: y = %.3f, f = %.3f; %d contexts%n",
                z, yGuess, e.prediction(), learner.statistics().contextsAlive());
    }
}
