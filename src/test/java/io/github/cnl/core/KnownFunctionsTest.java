package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.function.DoubleBinaryOperator;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Learning functions whose values are known, on held-out points of [0, 1]^2. The accuracies stated
 * are what the learner reaches with margin on these seeds (measured: piecewise affine, mean absolute
 * error 0.038 with k_N = 0 and 0.048 with k_N = 4, 96 % and 87 % of points within ε = 0.1; sine
 * ridge, 0.057 and 0.059).
 */
class KnownFunctionsTest {

    private static final DoubleBinaryOperator PIECEWISE_AFFINE =
            (x, y) -> x < 0.5 ? x + 2 * y : 1.5 - 2 * (x - 0.5) + 2 * y;
    private static final DoubleBinaryOperator SINE_RIDGE = (x, y) -> Math.sin(2 * Math.PI * (x + y));

    private static double[] learnAndMeasure(DoubleBinaryOperator f, double kN, int situations, double epsilon,
            double rho) {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(2).errorMargin(epsilon)
                .precisionRange(rho).neighborhoodMultiplier(kN).seed(1).build());
        SeededRandom random = new SeededRandom(2);
        for (int k = 0; k < situations; k++) {
            double x = random.nextDouble();
            double y = random.nextDouble();
            learner.learn(new double[] {x, y}, f.applyAsDouble(x, y));
        }
        int points = 2000;
        double mae = 0;
        double spread = 0;
        int within = 0;
        for (int g = 0; g < points; g++) {
            double x = random.nextDouble();
            double y = random.nextDouble();
            double truth = f.applyAsDouble(x, y);
            double e = Math.abs(learner.predict(new double[] {x, y}) - truth);
            mae += e / points;
            spread += Math.abs(truth) / points;
            within += e <= epsilon ? 1 : 0;
        }
        return new double[] {mae, within / (double) points, spread};
    }

    @ParameterizedTest(name = "k_N = {0}")
    @ValueSource(doubles = {0, 4})
    void piecewiseAffine_isLearntWithinTheErrorMarginOnHeldOutPoints(double kN) {
        double[] m = learnAndMeasure(PIECEWISE_AFFINE, kN, 5000, 0.1, 0.05);
        assertTrue(m[0] < 0.1, "mean absolute error " + m[0] + " within ε = 0.1");
        assertTrue(m[1] > 0.8, "fraction of held-out points within ε: " + m[1]);
    }

    @ParameterizedTest(name = "k_N = {0}")
    @ValueSource(doubles = {0, 4})
    void sineRidge_isLearntToATenthOfItsAmplitude(double kN) {
        double[] m = learnAndMeasure(SINE_RIDGE, kN, 8000, 0.1, 0.03);
        assertTrue(m[0] < 0.08, "mean absolute error " + m[0] + " below 0.08 (the function's mean |f| is "
                + m[2] + ")");
    }
}
