package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.tasks.arm.AnswerRule;
import io.github.cnl.tasks.arm.GoalError;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleFunction;

/**
 * A sweep episode of the planar arm answered by the authors' original exploitation
 * ({@link ArmExploitation#ORIGINAL}): the postures and goals of the paper's episode of the same seed
 * ({@link ComparisonEpisode#of}), learnt in training order by the learner the paper's episode
 * builds ({@link LearnerInverseModel.Parameters} with the cell's values and
 * {@link LearnerInverseModel#learnerSeed}), so the learner and its counts are those of the paper's
 * row of the same cell and seed; only the answers differ. Each goal is answered once, by
 * {@link AnswerRule#ORIGINAL}.
 */
final class OriginalSweepEpisode {

    private OriginalSweepEpisode() {
    }

    /**
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @return its values under the sweep's metric names
     */
    static Measures run(Cell cell, long seed) {
        return run(cell, seed, AnswerRule.ORIGINAL);
    }

    /**
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @param rule how the learner answers the goals
     * @return its values under the sweep's metric names
     */
    static Measures run(Cell cell, long seed, AnswerRule rule) {
        return answer(cell, seed, rule).measures();
    }

    /**
     * The picture of a cell's episode: its learner's contexts and the postures it answered.
     *
     * @param cell a planar sweep cell
     * @param seed the episode's seed
     * @param subtitle the picture's subtitle, its mean goal error aside
     * @return the picture, {@code subtitle} given the episode's mean goal error
     */
    static ArmPictures.Picture picture(Cell cell, long seed, DoubleFunction<String> subtitle) {
        Answered a = answer(cell, seed, AnswerRule.ORIGINAL);
        List<Point2> ends = new ArrayList<>();
        for (int i = 0; i < a.data.training().size(); i++) {
            ends.add(a.data.arm().endEffector(a.data.training().posture(i)));
        }
        return new ArmPictures.Picture(a.data.arm(), a.model.snapshot(), ends, a.data.goals(), a.postures,
                subtitle.apply(a.measures().get("mean_error")));
    }

    private static Answered answer(Cell cell, long seed, AnswerRule rule) {
        ComparisonEpisode data = ComparisonEpisode.of(cell, seed);
        PlanarArm arm = data.arm();
        LearnerInverseModel model = new LearnerInverseModel("learner", arm, new LearnerInverseModel.Parameters(
                cell.get(ArmAxes.PRECISION), cell.get(ArmAxes.NEIGHBORHOOD), cell.get(ArmAxes.ERROR_MARGIN),
                cell.get(ArmAxes.ENDOGENOUS_WEIGHT), LearnerInverseModel.learnerSeed(seed)), rule,
                config -> ArmStudies.withOptions(config, cell));
        long t0 = System.nanoTime();
        model.train(data.training());
        long t1 = System.nanoTime();
        List<Point2> goals = data.goals();
        double[] errors = new double[goals.size()];
        List<double[]> postures = new ArrayList<>(goals.size());
        for (int i = 0; i < errors.length; i++) {
            Point2 goal = goals.get(i);
            double[] posture = model.solve(goal);
            postures.add(posture);
            errors[i] = GoalError.normalized(goal, arm.endEffector(posture), arm.reachableZone());
        }
        long t2 = System.nanoTime();
        return new Answered(data, model, postures, ArmStudies.measures(errors, Double.NaN, model.statistics(),
                (t1 - t0) * 1e-9, (t2 - t1) * 1e-9));
    }

    /** A cell's episode answered: its data, its trained model, the postures answered and the measures. */
    private record Answered(ComparisonEpisode data, LearnerInverseModel model, List<double[]> postures,
            Measures measures) {
    }
}
