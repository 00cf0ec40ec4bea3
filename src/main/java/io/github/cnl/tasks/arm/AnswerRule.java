package io.github.cnl.tasks.arm;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.Query;
import io.github.cnl.tasks.TaskLearner;

/**
 * How a context learner trained on an {@link InverseKinematicsTask} (or on a planar {@link ArmTask},
 * {@link ArmTask#withAnswerRule}) answers a goal: the paper's rule (the default) or the authors'
 * original implementation's. Both give the goal's (x, y) as
 * sub-perceptions, take θ<sub>1</sub>..θ<sub>n−1</sub> from the centres of the answering context's
 * ranges and θ<sub>n</sub> from its model; they differ in which context answers and in how the
 * predicted θ<sub>n</sub> is decoded.
 */
public enum AnswerRule {
    /**
     * The paper's (docs/SPECIFICATION.md §6): {@link ContextLearner#exploit}, the context whose centre is
     * nearest on (x, y) among those valid on (x, y), and the predicted θ<sub>n</sub> as it is
     * ({@link InverseKinematicsTask#posture(io.github.cnl.core.Exploitation)}).
     */
    PAPER {
        @Override
        double[] posture(ContextLearner learner, InverseKinematicsTask task, Point2 goal) {
            return task.posture(learner.exploit(InverseKinematicsTask.goalIndices(), task.goal(goal)));
        }

        @Override
        Answer answer(TaskLearner learner, Query query) {
            return learner.answer(query);
        }

        @Override
        double lastAngle(double radians) {
            return radians;
        }
    },
    /**
     * The original implementation's: {@link ContextLearner#exploitAsOriginal}, where the angle
     * perceptions keep the stale values of the last training posture and count in the choice of
     * the context, and a predicted θ<sub>n</sub> out of range decoded to π
     * ({@link InverseKinematicsTask#postureAsOriginal}).
     */
    ORIGINAL {
        @Override
        double[] posture(ContextLearner learner, InverseKinematicsTask task, Point2 goal) {
            return task.postureAsOriginal(learner.exploitAsOriginal(InverseKinematicsTask.goalIndices(),
                    task.goal(goal)));
        }

        @Override
        Answer answer(TaskLearner learner, Query query) {
            return learner.answerAsOriginal(query);
        }

        @Override
        double lastAngle(double radians) {
            return InverseKinematicsTask.originalAngle(radians);
        }
    };

    /**
     * @param learner a learner trained on the task
     * @param task the task
     * @param goal the goal
     * @return the posture answered, in radians
     */
    abstract double[] posture(ContextLearner learner, InverseKinematicsTask task, Point2 goal);

    /**
     * @param learner a task learner trained on an arm task
     * @param query the arm task's query of a goal
     * @return the learner's answer by this rule ({@link ArmTask#answer})
     */
    abstract Answer answer(TaskLearner learner, Query query);

    /**
     * @param radians a predicted last angle, in radians
     * @return the last angle of the posture it stands for by this rule ({@link ArmTask#posture})
     */
    abstract double lastAngle(double radians);
}
