package io.github.cnl.cli;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.studies.AnswerData;
import io.github.cnl.studies.AnswerMethod;
import io.github.cnl.studies.AnsweredGoals;

/**
 * A toy answer method: each goal is answered by a training posture drawn at random (stream 77 of the
 * episode's seed), whatever the goal. It shows what a new method is: this one file and its
 * registration ({@link ToyAnswerMethodTest}).
 */
final class StoredPostureAtRandom implements AnswerMethod {

    /** The method's name in {@code --methods} and {@code compare.csv}. */
    static final String NAME = "random-posture";

    private static final long STREAM = 77;

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        SeededRandom rng = new SeededRandom(SeededRandom.derive(data.seed(), STREAM));
        double[] errors = new double[data.goalCount()];
        for (int g = 0; g < errors.length; g++) {
            errors[g] = data.error(g, data.posture((int) (rng.nextDouble() * data.size())));
        }
        return new AnsweredGoals(errors, 0, 0);
    }
}
