# One mistuning sweep as an Indexed Job: pod I runs `indicial sweep run` for task I (from
# JOB_COMPLETION_INDEX, which Kubernetes sets in every pod of an Indexed Job) of the plan on the
# shared volume, and writes task-I.json beside it. completions must equal the plan's tasks.
# See README.md: plan before, merge after.
apiVersion: batch/v1
kind: Job
metadata:
  name: indicial-sweep
spec:
  completionMode: Indexed
  completions: 4   # the plan's --tasks
  parallelism: 4   # pods at once
  backoffLimitPerIndex: 2  # a failed task is retried alone (Kubernetes >= 1.29)
  maxFailedIndexes: 0
  template:
    spec:
      restartPolicy: Never
      securityContext:
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: task
          image: indicial:latest
          args: ["sweep", "run", "--plan", "/sweep"]
          resources:
            requests: {cpu: "1", memory: 256Mi}
            limits: {memory: 1Gi}
          volumeMounts:
            - {name: sweep, mountPath: /sweep}
      volumes:
        - name: sweep
          persistentVolumeClaim: {claimName: indicial-sweep}  # ReadWriteMany, holds plan.json
