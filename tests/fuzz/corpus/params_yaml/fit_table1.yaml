tool: {name: sensornoise, version: 0.1.0}
recording: {path: /tmp/tmp.2N3t8034Q1/r.h5, sample_rate_hz: 10, samples: 3000}
conventions: values in the signal's units and seconds; white.density = N, the ARW/VRW coefficient (AV = N^2/tau; sqrt of the two-sided PSD; one-sided PSD level 2 N^2); gauss_markov sigma is the stationary std, tau_c_s the correlation time; random_walk.density = K (AV = K^2 tau/3); the kalman block is derived from the terms and recomputed when the file is read
channels:
  gyro/x:
    units: rad/s
    bias: {value: 0.08139342423}
    white: {density: 0.009995122834, density_stderr: 0.0001296563107}
    random_walk: {density: 0.001532614073, density_stderr: 0.0003515510673}
    classical:
      B: 0.006441549815
      B_tau_s: 12.8
      N: 0.009905836992
      N_tau_s: 0.1414213562
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 34.05375913
        - convention: B = ADEV floor / 0.664
          name: bias instability
          unit: deg/h
          value: 1328.665024
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -108.1309376
          note: ""
          objective: 101.2475509
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -193.8208131
          note: ""
          objective: 17.34950199
          parameters: 1
          spec: white
        - clean: true
          criterion: -169.8950187
          note: ""
          objective: 34.59938395
          parameters: 1
          spec: bias_instability
        - clean: true
          criterion: -186.2855451
          note: ""
          objective: 17.01348661
          parameters: 2
          spec: gm
        - clean: true
          criterion: -191.0004699
          note: ""
          objective: 30.19006637
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -186.8933825
          note: ""
          objective: 35.38272105
          parameters: 1
          spec: rate_ramp
        - clean: false
          criterion: -185.8144491
          note: quantization.q at its lower bound (term not supported)
          objective: 17.34948493
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -208.2357461
          note: ""
          objective: 14.10408204
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -201.9108161
          note: ""
          objective: 11.00351845
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -208.3337501
          note: selected
          objective: 11.57229591
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -201.042993
          note: ""
          objective: 19.07065886
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -164.9077495
          note: ""
          objective: 36.71769074
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -161.7563277
          note: random_walk.density at its lower bound (term not supported)
          objective: 34.6876935
          parameters: 2
          spec: bias_instability+random_walk
        - clean: true
          criterion: -203.3393667
          note: ""
          objective: 8.688365059
          parameters: 3
          spec: gm+random_walk
        - clean: false
          criterion: -182.9941002
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 30.19005647
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -143.6756403
          note: ""
          objective: 60.63903165
          parameters: 2
          spec: quantization+rate_ramp
        - clean: false
          criterion: -161.8722511
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 34.61032897
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: true
          criterion: -197.3072105
          note: ""
          objective: 14.25947974
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -200.3110427
          note: quantization.q at its lower bound (term not supported)
          objective: 11.56572497
          parameters: 3
          spec: quantization+white+random_walk
        - clean: true
          criterion: -201.2460489
          note: ""
          objective: 11.00516554
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: true
          criterion: -196.1999723
          note: ""
          objective: 7.442815128
          parameters: 4
          spec: white+gm+random_walk
        - clean: false
          criterion: -200.3090139
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 11.56492494
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: false
          criterion: -200.1606095
          note: quantization.q at its lower bound (term not supported)
          objective: 14.25716385
          parameters: 3
          spec: quantization+white+bias_instability
        - clean: true
          criterion: -193.9849551
          note: ""
          objective: 10.88783976
          parameters: 4
          spec: white+bias_instability+gm
        - clean: true
          criterion: -200.472141
          note: ""
          objective: 13.06585871
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: true
          criterion: -196.5407352
          note: ""
          objective: 7.349722311
          parameters: 4
          spec: quantization+gm+random_walk
        - clean: false
          criterion: -195.3293653
          note: bias_instability.b at its lower bound (term not supported)
          objective: 8.686216762
          parameters: 4
          spec: bias_instability+gm+random_walk
        - clean: false
          criterion: -188.7617078
          note: random_walk.density at its lower bound (term not supported)
          objective: 8.202204668
          parameters: 5
          spec: gm+gm+random_walk
        - clean: true
          criterion: -196.7555481
          note: ""
          objective: 8.201206213
          parameters: 4
          spec: gm+gm
        - clean: false
          criterion: -195.329236
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 8.686162096
          parameters: 4
          spec: gm+random_walk+rate_ramp
      discrepancy: 0
      effective_points: 10
      iterations: 23
      message: "Parameter tolerance reached. Relative step_norm: 1.265587e-12 <= 1.000000e-10.; PSD fit not usable (CONVERGENCE); no comparison"
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.03160921147, 0.02235371491, 0.01581389186, 0.0112030964, 0.007980867552, 0.005807430427, 0.004541076251, 0.004222225198, 0.00489352537, 0.006483771336]
      objective: 11.57229591
      psd_fit:
        agree: false
        noise_model:
          bias:
            value: 0
          random_walk:
            density: 1.397563133e-06
          white:
            density: 0.01009297353
        parameters:
          - agree: true
            allan: 0.009995122834
            identifiable_from_psd: true
            name: white.density
            psd: 0.01009297353
            z: -0.5367466163
          - agree: false
            allan: 0.001532614073
            identifiable_from_psd: true
            name: random_walk.density
            psd: 1.397563133e-06
            z: 30.5170415
        summary: PSD fit not usable (CONVERGENCE); no comparison
        termination: CONVERGENCE
        threshold_z: 3
        usable: false
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.13299763, 1.189219716, 1.271376389, 1.395295123, 1.675035849]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8667880583, 0.8104086925, 0.7281361776, 0.6050401222, 0.3428398517]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [0.9847558138, 0.9971843016, 1.027467365, 1.065575383, 1.029293446, 0.9084096483, 0.9922880212, 1.013448696, 0.961153641, 0.7606200716]
        worst_ratio: 0.7606200716
        worst_tau_s: 51.2
      selection_reason: "'white+random_walk' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -208.333750 among the clean candidates; runner-up 'white+bias_instability' at +0.098004"
      spec: white+random_walk
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [random_walk]
      continuous:
        F: [[0]]
        G: [[1]]
        Q: [[2.348905896e-06]]
        R: 9.990248048e-05
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[2.348905896e-07]]
        H: [[1]]
        R: 0.0009990248048
      steady_state: {bias_gain: 0.0152165099, time_constant_s: 6.521681439, innovation_variance: 0.001014461366}
  gyro/y:
    units: rad/s
    bias: {value: 0.4213638912}
    white: {density: 0.0103315263, density_stderr: 0.0001337874059}
    random_walk: {density: 0.001336503716, density_stderr: 0.0003471772974}
    classical:
      B: 0.006195130272
      B_tau_s: 12.8
      N: 0.01041900146
      N_tau_s: 0.1414213562
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 35.81788862
        - convention: B = ADEV floor / 0.664
          name: bias instability
          unit: deg/h
          value: 1277.837345
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -110.659892
          note: ""
          objective: 98.9769292
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -196.1762742
          note: ""
          objective: 15.12124293
          parameters: 1
          spec: white
        - clean: true
          criterion: -173.4373192
          note: ""
          objective: 30.63823638
          parameters: 1
          spec: bias_instability
        - clean: true
          criterion: -188.3945553
          note: ""
          objective: 15.02866234
          parameters: 2
          spec: gm
        - clean: true
          criterion: -192.5477181
          note: ""
          objective: 28.47267927
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -187.1989552
          note: ""
          objective: 35.22432945
          parameters: 1
          spec: rate_ramp
        - clean: false
          criterion: -188.1699066
          note: quantization.q at its lower bound (term not supported)
          objective: 15.12124263
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -205.271669
          note: ""
          objective: 19.04442282
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -210.1242446
          note: ""
          objective: 2.577621007
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -217.344022
          note: selected
          objective: 2.854896382
          parameters: 2
          spec: white+random_walk
        - clean: true
          criterion: -211.1807375
          note: ""
          objective: 9.368307682
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -165.7202995
          note: ""
          objective: 36.88783383
          parameters: 2
          spec: quantization+random_walk
        - clean: false
          criterion: -165.3485905
          note: random_walk.density at its lower bound (term not supported)
          objective: 30.6820104
          parameters: 2
          spec: bias_instability+random_walk
        - clean: false
          criterion: -207.0778505
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 5.222637615
          parameters: 3
          spec: gm+random_walk
        - clean: false
          criterion: -184.5413411
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 28.47267495
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: true
          criterion: -180.428549
          note: ""
          objective: 14.96472044
          parameters: 3
          spec: quantization+gm
        - clean: false
          criterion: -191.6069911
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 3.420838254
          parameters: 3
          spec: bias_instability+gm
        - clean: false
          criterion: -199.7873365
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 4.978140522
          parameters: 4
          spec: gm+gm
        - clean: false
          criterion: -201.3003469
          note: gauss_markov[0].tau_c_s at its lower bound (term not supported)
          objective: 11.46181139
          parameters: 3
          spec: gm+rate_ramp
        - clean: true
          criterion: -209.7958033
          note: ""
          objective: 2.441997767
          parameters: 3
          spec: quantization+white+random_walk
        - clean: false
          criterion: -209.3347351
          note: bias_instability.b at its lower bound (term not supported)
          objective: 2.854348645
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: false
          criterion: -202.1188605
          note: random_walk.density at its lower bound (term not supported)
          objective: 2.57770854
          parameters: 4
          spec: white+gm+random_walk
        - clean: false
          criterion: -209.3319175
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 2.853825125
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: true
          criterion: -203.4600401
          note: ""
          objective: 8.974593284
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: true
          criterion: -205.8290773
          note: ""
          objective: 6.69850157
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: false
          criterion: -202.1172463
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 2.577581336
          parameters: 4
          spec: white+gm+rate_ramp
        - clean: true
          criterion: -202.6513575
          note: ""
          objective: 2.141332405
          parameters: 4
          spec: quantization+white+gm
        - clean: false
          criterion: -202.1196192
          note: bias_instability.b at its lower bound (term not supported)
          objective: 2.577782874
          parameters: 4
          spec: white+bias_instability+gm
        - clean: true
          criterion: -194.11232
          note: ""
          objective: 2.577692287
          parameters: 5
          spec: white+gm+gm
        - clean: false
          criterion: -165.42098
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 30.643531
          parameters: 2
          spec: bias_instability+rate_ramp
      discrepancy: 0
      effective_points: 10
      iterations: 23
      message: "Function tolerance reached. |cost_change|/cost: 4.328477e-15 <= 1.000000e-12"
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.03267252163, 0.02310489443, 0.01634309327, 0.01157175861, 0.008226013342, 0.005938235554, 0.004526511707, 0.003995075606, 0.004405935147, 0.005707016049]
      objective: 2.854896382
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          random_walk:
            density: 0.001091523364
          white:
            density: 0.01025402976
        parameters:
          - agree: true
            allan: 0.0103315263
            identifiable_from_psd: true
            name: white.density
            psd: 0.01025402976
            z: 0.4055595101
          - agree: true
            allan: 0.001336503716
            identifiable_from_psd: true
            name: random_walk.density
            psd: 0.001091523364
            z: 0.04590878247
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.189219716, 1.271376389, 1.395295123, 1.595543548]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8104086925, 0.7281361776, 0.6050401222, 0.4136514057]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [1.007489634, 1.009276057, 0.9840221293, 0.9702398294, 0.9788797744, 0.9691972225, 0.9648957204, 1.030097261, 0.9813224544, 0.8574424916]
        worst_ratio: 0.8574424916
        worst_tau_s: 51.2
      selection_reason: "'white+random_walk' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -217.344022 among the clean candidates; runner-up 'white+rate_ramp' at +6.163285"
      spec: white+random_walk
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [random_walk]
      continuous:
        F: [[0]]
        G: [[1]]
        Q: [[1.786242182e-06]]
        R: 0.0001067404357
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[1.786242182e-07]]
        H: [[1]]
        R: 0.001067404357
      steady_state: {bias_gain: 0.01285276749, time_constant_s: 7.730317708, innovation_variance: 0.001081302081}
  gyro/z:
    units: rad/s
    bias: {value: 0.1726398125}
    white: {density: 0.009921996692, density_stderr: 0.0001289355275}
    random_walk: {density: 0.001771649652, density_stderr: 0.0003883127616}
    classical:
      B: 0.006840530545
      B_tau_s: 12.8
      N: 0.009874461408
      N_tau_s: 0.1414213562
      conventional:
        - convention: IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N
          name: ARW
          unit: deg/sqrt(h)
          value: 33.94589782
        - convention: B = ADEV floor / 0.664
          name: bias instability
          unit: deg/h
          value: 1410.960707
      method: "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 line at tau = 3 s"
    fit:
      candidates:
        - clean: true
          criterion: -105.2697665
          note: ""
          objective: 101.5702261
          parameters: 1
          spec: quantization
        - clean: true
          criterion: -190.3219875
          note: ""
          objective: 18.49825513
          parameters: 1
          spec: white
        - clean: true
          criterion: -175.1324156
          note: ""
          objective: 28.50762401
          parameters: 1
          spec: bias_instability
        - clean: true
          criterion: -182.9881489
          note: ""
          objective: 17.97734543
          parameters: 2
          spec: gm
        - clean: true
          criterion: -192.3622006
          note: ""
          objective: 26.05389029
          parameters: 1
          spec: random_walk
        - clean: true
          criterion: -185.0560808
          note: ""
          objective: 34.30079385
          parameters: 1
          spec: rate_ramp
        - clean: true
          criterion: -166.4043683
          note: ""
          objective: 34.79783121
          parameters: 2
          spec: quantization+random_walk
        - clean: true
          criterion: -213.6072631
          note: selected
          objective: 5.019895831
          parameters: 2
          spec: white+random_walk
        - clean: false
          criterion: -167.0192494
          note: random_walk.density at its lower bound (term not supported)
          objective: 28.56082957
          parameters: 2
          spec: bias_instability+random_walk
        - clean: true
          criterion: -207.559576
          note: ""
          objective: 3.224494425
          parameters: 3
          spec: gm+random_walk
        - clean: false
          criterion: -184.3558285
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 26.05388591
          parameters: 2
          spec: random_walk+rate_ramp
        - clean: false
          criterion: -182.3156171
          note: quantization.q at its lower bound (term not supported)
          objective: 18.49824555
          parameters: 2
          spec: quantization+white
        - clean: true
          criterion: -202.1669377
          note: ""
          objective: 18.59181567
          parameters: 2
          spec: white+bias_instability
        - clean: true
          criterion: -205.8839124
          note: ""
          objective: 4.970013656
          parameters: 3
          spec: white+gm
        - clean: true
          criterion: -206.8877057
          note: ""
          objective: 11.31517064
          parameters: 2
          spec: white+rate_ramp
        - clean: true
          criterion: -148.0602363
          note: ""
          objective: 54.25415516
          parameters: 2
          spec: quantization+rate_ramp
        - clean: true
          criterion: -166.9866471
          note: ""
          objective: 28.46520466
          parameters: 2
          spec: bias_instability+rate_ramp
        - clean: true
          criterion: -201.7664905
          note: ""
          objective: 8.170471057
          parameters: 3
          spec: gm+rate_ramp
        - clean: false
          criterion: -205.6010513
          note: quantization.q at its lower bound (term not supported)
          objective: 5.01989609
          parameters: 3
          spec: quantization+white+random_walk
        - clean: true
          criterion: -206.2178969
          note: ""
          objective: 4.453783131
          parameters: 3
          spec: white+bias_instability+random_walk
        - clean: true
          criterion: -199.5695194
          note: ""
          objective: 2.9123528
          parameters: 4
          spec: white+gm+random_walk
        - clean: false
          criterion: -205.6008373
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 5.019895601
          parameters: 3
          spec: white+random_walk+rate_ramp
        - clean: true
          criterion: -199.8849961
          note: ""
          objective: 2.828980302
          parameters: 4
          spec: quantization+gm+random_walk
        - clean: true
          criterion: -199.5695697
          note: ""
          objective: 3.220091242
          parameters: 4
          spec: bias_instability+gm+random_walk
        - clean: false
          criterion: -191.754879
          note: random_walk.density at its lower bound (term not supported)
          objective: 3.195485543
          parameters: 5
          spec: gm+gm+random_walk
        - clean: true
          criterion: -199.7603315
          note: ""
          objective: 3.195506153
          parameters: 4
          spec: gm+gm
        - clean: false
          criterion: -199.5526015
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 3.22449245
          parameters: 4
          spec: gm+random_walk+rate_ramp
        - clean: false
          criterion: -198.9003831
          note: quantization.q at its lower bound (term not supported)
          objective: 11.22240524
          parameters: 3
          spec: quantization+white+rate_ramp
        - clean: true
          criterion: -204.1507187
          note: ""
          objective: 6.000071452
          parameters: 3
          spec: white+bias_instability+rate_ramp
        - clean: false
          criterion: -197.8774397
          note: rate_ramp.r at its lower bound (term not supported)
          objective: 4.970013303
          parameters: 4
          spec: white+gm+rate_ramp
      discrepancy: 0
      effective_points: 10
      iterations: 18
      message: "Function tolerance reached. |cost_change|/cost: 8.846574e-16 <= 1.000000e-12"
      method: weighted least squares of the overlapping Allan variance in linear space, weights from the EDF at the current model, iteratively re-weighted
      model_adev: [0.03137860929, 0.02219156366, 0.01570180318, 0.0111310853, 0.00795022182, 0.005840719775, 0.004698828761, 0.004591674186, 0.005534409441, 0.00744921122]
      objective: 5.019895831
      psd_fit:
        agree: true
        noise_model:
          bias:
            value: 0
          random_walk:
            density: 0.003962489612
          white:
            density: 0.009901403314
        parameters:
          - agree: true
            allan: 0.009921996692
            identifiable_from_psd: true
            name: white.density
            psd: 0.009901403314
            z: 0.1113159993
          - agree: true
            allan: 0.001771649652
            identifiable_from_psd: true
            name: random_walk.density
            psd: 0.003962489612
            z: -1.860576219
        summary: Allan and PSD fits agree within 3.0 sigma
        termination: CONVERGENCE
        threshold_z: 3
        usable: true
      quality:
        accept_high: [1.1, 1.1, 1.1, 1.1, 1.1, 1.117641067, 1.167414561, 1.305549881, 1.445691884, 1.675035849]
        accept_low: [0.9, 0.9, 0.9, 0.9, 0.9, 0.8821862277, 0.8322735022, 0.6940211716, 0.555682427, 0.3428398517]
        confidence: 0.95
        floor: 0.1
        inside: [true, true, true, true, true, true, true, true, true, true]
        judged: 10
        outside: 0
        ratio: [0.9874439622, 1.002715622, 1.027175043, 1.000650679, 1.037988017, 1.029313436, 0.9969235825, 0.9896269517, 0.9816431637, 0.9291045968]
        worst_ratio: 0.9291045968
        worst_tau_s: 51.2
      selection_reason: "'white+random_walk' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = -213.607263 among the clean candidates; runner-up 'gm+random_walk' at +6.047687"
      spec: white+random_walk
      termination: CONVERGENCE
      usable: true
    kalman:
      states: [random_walk]
      continuous:
        F: [[0]]
        G: [[1]]
        Q: [[3.13874249e-06]]
        R: 9.844601835e-05
      discrete:
        dt_s: 0.1
        Phi: [[1]]
        Qd: [[3.13874249e-07]]
        H: [[1]]
        R: 0.0009844601835
      steady_state: {bias_gain: 0.0176970747, time_constant_s: 5.600502608, innovation_variance: 0.001002196123}
